use aab_rotor::*;
use std::time::Instant;
fn main() {
    let p = RotorParams::default();
    let mut r = RotorAmb::new(&p).unwrap();
    println!("init {:?}", r.output());
    let inp = RotorInput::default();
    let h = 10e-6;
    let n = 20000;
    let t0 = Instant::now();
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
    }
    let el = t0.elapsed().as_secs_f64();
    println!(
        "levitated: {:.2} us/step; out {:?}",
        el / n as f64 * 1e6,
        r.output()
    );
    let mut q = p.clone();
    q.amb_failure_time = 0.001;
    let mut r = RotorAmb::new(&q).unwrap();
    let t0 = Instant::now();
    let n = 50000;
    let mut maxf: f64 = 0.0;
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
        let o = r.output();
        maxf = maxf.max(o.normal_force[0]);
        if i % 2500 == 0 {
            println!(
                "t={:.4} yA={:.3e} yB={:.3e} fn={:?} om={:.2} pen={:?}",
                (i + 1) as f64 * h,
                o.rotor_displacement[0][1],
                o.rotor_displacement[1][1],
                o.normal_force,
                o.spin_speed,
                o.penetration
            );
        }
    }
    let el = t0.elapsed().as_secs_f64();
    println!(
        "drop: {:.2} us/step max fn {maxf}; out {:?}",
        el / n as f64 * 1e6,
        r.output()
    );
}
