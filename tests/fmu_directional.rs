//! fmi3GetDirectionalDerivative and fmi2GetDirectionalDerivative of ActiveAuxiliaryBearing,
//! as an importer calls them: the sensitivities of the state derivatives and the outputs to the
//! states and the inputs against central differences of the FMU's own derivatives and outputs
//! (the ODE is affine within a mode, so a difference is exact up to round-off), Co-Simulation
//! outputs that follow no input of the same instant, and refusals where the call does not
//! apply. RotorAMB likewise, its nonlinear contact law differentiated exactly at the point.

mod fmu_common;

use fmu_common::*;

/// Value references of the derivatives, states and Float64 outputs of the FMI 3.0 description.
fn references(xml: &str) -> (Vec<u32>, Vec<u32>, Vec<u32>) {
    let mut der = Vec::new();
    let mut states = Vec::new();
    let mut outputs = Vec::new();
    for line in xml.lines().filter(|l| l.contains("<Float64 ")) {
        let attr = |a: &str| {
            line.split(&format!(" {a}=\""))
                .nth(1)
                .map(|r| r.split('"').next().unwrap().to_string())
        };
        let vr: u32 = attr("valueReference").unwrap().parse().unwrap();
        if let Some(s) = attr("derivative") {
            der.push(vr);
            states.push(s.parse().unwrap());
        } else if attr("causality").as_deref() == Some("output") {
            outputs.push(vr);
        }
    }
    (der, states, outputs)
}

struct Probe<'a> {
    i: Inst<'a>,
    der: Vec<u32>,
    states: Vec<u32>,
    outputs: Vec<u32>,
}

impl Probe<'_> {
    fn dd(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknowns.len()];
        let s = unsafe {
            self.i.fmu.lib.fmi3GetDirectionalDerivative(
                self.i.ptr,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (s, out)
    }
    /// Derivatives then outputs at the states `x`.
    fn eval(&self, x: &[f64]) -> Vec<f64> {
        let lib = &self.i.fmu.lib;
        assert_eq!(
            unsafe { lib.fmi3SetContinuousStates(self.i.ptr, x.as_ptr(), x.len()) },
            OK
        );
        let mut dx = vec![0.0; x.len()];
        let s =
            unsafe { lib.fmi3GetContinuousStateDerivatives(self.i.ptr, dx.as_mut_ptr(), dx.len()) };
        assert_eq!(s, OK);
        let (s, y) = self.i.get(&self.outputs);
        assert_eq!(s, OK);
        dx.extend(y);
        dx
    }
}

/// Along every state and each input, the derivatives' and outputs' sensitivity equals a central
/// difference to 1e-6 of the column's largest entry plus the difference's round-off (1e-13 of
/// the values over the step), at a state off the rest with a contact force applied and the
/// controller on; seeds add up (a two-state seed is the sum of its columns).
#[test]
fn directional_derivatives_match_central_differences() {
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    assert!(fmu.xml.contains("providesDirectionalDerivatives=\"true\""));
    let (der, states, outputs) = references(&fmu.xml);
    let i = fmu.instantiate_me("dd").expect("Model Exchange instance");
    let lib = &fmu.lib;
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.set_bool(fmu.vr("pid.enabled"), true), OK);
    assert_eq!(i.exit_init(), OK);
    let force = [fmu.vr("contactForce.x"), fmu.vr("contactForce.y")];
    assert_eq!(i.set(&force, &[30.0, -100.0]), OK);
    let mut f = [false; 5];
    let mut next = 0.0;
    let [a, b, c, d, e] = &mut f;
    assert_eq!(
        unsafe { lib.fmi3UpdateDiscreteStates(i.ptr, a, b, c, d, e, &mut next) },
        OK
    );
    assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(i.ptr) }, OK);
    let p = Probe {
        i,
        der,
        states,
        outputs,
    };
    let n = p.states.len();
    let mut x = vec![0.0; n];
    assert_eq!(
        unsafe { lib.fmi3GetContinuousStates(p.i.ptr, x.as_mut_ptr(), n) },
        OK
    );
    let nominal = {
        let mut v = vec![0.0; n];
        unsafe { lib.fmi3GetNominalsOfContinuousStates(p.i.ptr, v.as_mut_ptr(), n) };
        v
    };
    for (k, xk) in x.iter_mut().enumerate() {
        *xk += 0.3 * nominal[k] * ((k % 7) as f64 - 3.0) / 3.0;
    }
    let unknowns: Vec<u32> = p.der.iter().chain(&p.outputs).copied().collect();
    let f0 = p.eval(&x);
    let fsize = f0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut knowns: Vec<(u32, f64)> = p
        .states
        .iter()
        .copied()
        .zip(nominal.iter().map(|v| 1e-3 * v))
        .collect();
    knowns.extend(force.iter().map(|&vr| (vr, 1.0)));
    for &(vr, h) in &knowns {
        let (s, jv) = p.dd(&unknowns, &[vr], &[1.0]);
        assert_eq!(s, OK, "{:?}", p.i.messages());
        let (fp, fm) = match p.states.iter().position(|&s| s == vr) {
            Some(k) => {
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[k] += h;
                xm[k] -= h;
                (p.eval(&xp), p.eval(&xm))
            }
            None => {
                let j = force.iter().position(|&f| f == vr).unwrap();
                let base = [30.0, -100.0];
                let mut up = base;
                up[j] += h;
                assert_eq!(p.i.set(&force, &up), OK);
                let fp = p.eval(&x);
                up[j] -= 2.0 * h;
                assert_eq!(p.i.set(&force, &up), OK);
                let fm = p.eval(&x);
                assert_eq!(p.i.set(&force, &base), OK);
                (fp, fm)
            }
        };
        let fd: Vec<f64> = fp
            .iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        let size = fd.iter().chain(&jv).fold(0.0f64, |m, v| m.max(v.abs()));
        for (r, (&j, &d)) in jv.iter().zip(&fd).enumerate() {
            let tol = 1e-6 * size + 1e-13 * fsize / h;
            assert!(
                (j - d).abs() <= tol,
                "known {vr}, unknown {}: {j} against {d}",
                unknowns[r]
            );
        }
    }
    // Linear in the seed: two states at once give the sum of their columns.
    let (k1, k2) = (p.states[3], p.states[n - 5]);
    let (_, a) = p.dd(&unknowns, &[k1], &[2.0]);
    let (_, b) = p.dd(&unknowns, &[k2], &[-1.5]);
    let (_, ab) = p.dd(&unknowns, &[k1, k2], &[2.0, -1.5]);
    for r in 0..unknowns.len() {
        assert!(
            (ab[r] - a[r] - b[r]).abs() <= 1e-12 * (a[r].abs() + b[r].abs()),
            "{r}"
        );
    }
    // Refused: a parameter as known, a state as unknown, a repeated known, unequal lengths.
    let param = fmu.vr("pid.enabled");
    assert_eq!(p.dd(&unknowns, &[param], &[1.0]).0, ERROR);
    assert_eq!(p.dd(&[p.states[0]], &[p.states[0]], &[1.0]).0, ERROR);
    assert_eq!(p.dd(&unknowns, &[k1, k1], &[1.0, 1.0]).0, ERROR);
    let mut out = [0.0; 1];
    let s = unsafe {
        lib.fmi3GetDirectionalDerivative(
            p.i.ptr,
            unknowns.as_ptr(),
            1,
            [k1].as_ptr(),
            1,
            [1.0].as_ptr(),
            0,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, ERROR);
}

/// Co-Simulation: the outputs follow no input at the same instant (the description's
/// dependencies="" under Co-Simulation), and the states are no knowns there.
#[test]
fn co_simulation_outputs_do_not_follow_the_inputs_of_the_instant() {
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    let (_, states, outputs) = references(&fmu.xml);
    let i = fmu.instantiate("cs");
    i.init();
    let force = fmu.vr("contactForce.y");
    assert_eq!(i.set(&[force], &[-100.0]), OK);
    assert_eq!(i.step(0.0, 1e-5), OK);
    let mut out = vec![f64::NAN; outputs.len()];
    let s = unsafe {
        fmu.lib.fmi3GetDirectionalDerivative(
            i.ptr,
            outputs.as_ptr(),
            outputs.len(),
            [force].as_ptr(),
            1,
            [1.0].as_ptr(),
            1,
            out.as_mut_ptr(),
            out.len(),
        )
    };
    assert_eq!(s, OK, "{:?}", i.messages());
    assert!(out.iter().all(|&v| v == 0.0), "{out:?}");
    let s = unsafe {
        fmu.lib.fmi3GetDirectionalDerivative(
            i.ptr,
            outputs.as_ptr(),
            1,
            [states[0]].as_ptr(),
            1,
            [1.0].as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, ERROR);
}

/// A RotorAMB Model Exchange instance, dropped (`amb.failureTime` = `failure`), in
/// Continuous-Time Mode at t = 0.
fn rotor_me(fmu: &Fmu, failure: f64) -> Probe<'_> {
    let (der, states, outputs) = references(&fmu.xml);
    let i = fmu
        .instantiate_me("rotor")
        .expect("Model Exchange instance");
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.set(&[fmu.vr("amb.failureTime")], &[failure]), OK);
    assert_eq!(i.exit_init(), OK);
    let mut f = [false; 5];
    let mut next = 0.0;
    let [a, b, c, d, e] = &mut f;
    let lib = &fmu.lib;
    assert_eq!(
        unsafe { lib.fmi3UpdateDiscreteStates(i.ptr, a, b, c, d, e, &mut next) },
        OK
    );
    assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(i.ptr) }, OK);
    Probe {
        i,
        der,
        states,
        outputs,
    }
}

/// The rotor's inputs (bearing displacement, velocity: A x, A y, B x, B y each) in the order
/// of their value references 1-8.
const ROTOR_INPUTS: [u32; 8] = [1, 2, 3, 4, 5, 6, 7, 8];

/// Central differences of the rotor's derivatives and outputs along every state and input
/// against its directional derivatives, at the states `x` and the inputs `u`. Steps: 1e-6 of
/// each state's nominal (~1e-9 m of rotor displacement, 1e-7 m/s of velocity), 1e-9 m and
/// 1e-7 m/s for the inputs: small against where the contact law bends (over the micrometres
/// of penetration, the friction over v_ε = 1e-2 m/s), so the truncation (h/δ)² is ~1e-9 of
/// the terms an entry sums. Tolerance per entry as `aab_rotor::ode_jacobian`'s test: 1e-5 of
/// the entry plus 1e-8 of the column's largest (derivatives and outputs apart: terms cancel
/// up to ~1e3-fold in the friction's entries at zero sliding), plus the round-off, 1e-14 of
/// the row's values over the step (the contact force's Newton solve stops at 1e-15 in ln f).
fn rotor_check(p: &Probe, x: &[f64], u: &[f64; 8]) {
    let lib = &p.i.fmu.lib;
    let n = x.len();
    let nominal = {
        let mut v = vec![0.0; n];
        unsafe { lib.fmi3GetNominalsOfContinuousStates(p.i.ptr, v.as_mut_ptr(), n) };
        v
    };
    assert_eq!(p.i.set(&ROTOR_INPUTS, u), OK);
    let unknowns: Vec<u32> = p.der.iter().chain(&p.outputs).copied().collect();
    let f0 = p.eval(x);
    let fsize = f0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut knowns: Vec<(u32, f64)> = p
        .states
        .iter()
        .copied()
        .zip(nominal.iter().map(|v| 1e-6 * v))
        .collect();
    knowns.extend(
        ROTOR_INPUTS
            .iter()
            .map(|&vr| (vr, if vr % 2 == 1 { 1e-9 } else { 1e-7 })),
    );
    for &(vr, h) in &knowns {
        p.eval(x);
        let (s, jv) = p.dd(&unknowns, &[vr], &[1.0]);
        assert_eq!(s, OK, "{:?}", p.i.messages());
        let (fp, fm) = match p.states.iter().position(|&s| s == vr) {
            Some(k) => {
                let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
                xp[k] += h;
                xm[k] -= h;
                (p.eval(&xp), p.eval(&xm))
            }
            None => {
                let j = (vr - 1) as usize;
                let mut up = *u;
                up[j] += h;
                assert_eq!(p.i.set(&ROTOR_INPUTS, &up), OK);
                let fp = p.eval(x);
                up[j] -= 2.0 * h;
                assert_eq!(p.i.set(&ROTOR_INPUTS, &up), OK);
                let fm = p.eval(x);
                assert_eq!(p.i.set(&ROTOR_INPUTS, u), OK);
                (fp, fm)
            }
        };
        let fd: Vec<f64> = fp
            .iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        let nd = p.der.len();
        for (r, (&j, &d)) in jv.iter().zip(&fd).enumerate() {
            // The column's largest entry among the derivatives, or among the outputs.
            let group = if r < nd { 0..nd } else { nd..jv.len() };
            let col = group.fold(0.0f64, |m, k| m.max(jv[k].abs()).max(fd[k].abs()));
            let row = fp[r].abs().max(fm[r].abs()).max(1e-6 * fsize);
            let tol = 1e-5 * j.abs().max(d.abs()) + 1e-8 * col + 1e-14 * row / h;
            assert!(
                (j - d).abs() <= tol,
                "known {vr}, unknown {}: {j} against {d} (tol {tol})",
                unknowns[r]
            );
        }
    }
}

/// RotorAMB: the sensitivities of the derivatives and outputs (the contact law of eq. (2)-(4)
/// with friction is nonlinear: differentiated exactly at the point, `aab_rotor::ode_jacobian`)
/// against central differences through fmi3GetDirectionalDerivative, levitated out of
/// contact, and dropped with both auxiliary bearings pushed into the rotor by their inputs,
/// A with its tangential velocity cancelling the surface speed Ω R (where the regularised
/// friction is steepest), B sliding; seeds add up.
#[test]
fn rotor_directional_derivatives_match_central_differences() {
    let fmu = Fmu::load("RotorAMB");
    assert!(fmu.xml.contains("providesDirectionalDerivatives=\"true\""));
    let lib = &fmu.lib;
    for failure in [1e9, 0.0] {
        let p = rotor_me(&fmu, failure);
        let n = p.states.len();
        let mut x = vec![0.0; n];
        assert_eq!(
            unsafe { lib.fmi3GetContinuousStates(p.i.ptr, x.as_mut_ptr(), n) },
            OK
        );
        let nominal = {
            let mut v = vec![0.0; n];
            unsafe { lib.fmi3GetNominalsOfContinuousStates(p.i.ptr, v.as_mut_ptr(), n) };
            v
        };
        // Off the rest by a little of every state (the rotor stays near the centre).
        for (k, xk) in x.iter_mut().enumerate().take(n - 2) {
            *xk += 1e-3 * nominal[k] * ((k % 7) as f64 - 3.0) / 3.0;
        }
        let (c, omega, radius) = (0.5e-3, x[n - 2], 20e-3);
        let u = if failure > 0.0 {
            [0.0; 8]
        } else {
            // A lifted by c + 3 µm under the rotor (n = -y, t = +x), its x velocity cancelling
            // Ω R but for 2 mm/s; B pushed sideways by c + 2 µm.
            [
                0.0,
                omega * radius - 2e-3,
                c + 3e-6,
                0.01,
                -(c + 2e-6),
                0.02,
                0.0,
                -0.03,
            ]
        };
        assert_eq!(p.i.set(&ROTOR_INPUTS, &u), OK);
        p.eval(&x);
        let (s, forces) = p.i.get(&[
            fmu.vr("auxBearingA.normalForce"),
            fmu.vr("auxBearingB.normalForce"),
        ]);
        assert_eq!(s, OK);
        if failure > 0.0 {
            assert_eq!(forces, [0.0, 0.0]);
        } else {
            assert!(forces.iter().all(|&f| f > 100.0), "{forces:?}");
        }
        rotor_check(&p, &x, &u);
        // Linear in the seed: a state and an input at once give the sum of their columns.
        let unknowns: Vec<u32> = p.der.iter().chain(&p.outputs).copied().collect();
        let (k1, k2) = (p.states[11], 4);
        let (_, a) = p.dd(&unknowns, &[k1], &[2.0]);
        let (_, b) = p.dd(&unknowns, &[k2], &[-1.5]);
        let (_, ab) = p.dd(&unknowns, &[k1, k2], &[2.0, -1.5]);
        for r in 0..unknowns.len() {
            assert!(
                (ab[r] - a[r] - b[r]).abs() <= 1e-12 * (a[r].abs() + b[r].abs()),
                "{r}"
            );
        }
    }
}

/// RotorAMB under Co-Simulation: the outputs follow no input at the same instant (an input
/// changes no output before the next step), so their sensitivities to the inputs are 0 even in
/// contact; the states are no knowns there.
#[test]
fn rotor_co_simulation_outputs_do_not_follow_the_inputs_of_the_instant() {
    let fmu = Fmu::load("RotorAMB");
    let (_, states, outputs) = references(&fmu.xml);
    let i = fmu.instantiate("cs");
    i.init();
    assert_eq!(i.set(&[3], &[0.5e-3 + 3e-6]), OK);
    assert_eq!(i.step(0.0, 1e-6), OK);
    let mut out = vec![f64::NAN; outputs.len()];
    let s = unsafe {
        fmu.lib.fmi3GetDirectionalDerivative(
            i.ptr,
            outputs.as_ptr(),
            outputs.len(),
            ROTOR_INPUTS.as_ptr(),
            8,
            [1.0; 8].as_ptr(),
            8,
            out.as_mut_ptr(),
            out.len(),
        )
    };
    assert_eq!(s, OK, "{:?}", i.messages());
    assert!(out.iter().all(|&v| v == 0.0), "{out:?}");
    let s = unsafe {
        fmu.lib.fmi3GetDirectionalDerivative(
            i.ptr,
            outputs.as_ptr(),
            1,
            [states[0]].as_ptr(),
            1,
            [1.0].as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, ERROR);
}

/// RotorAMB, FMI 2.0: fmi2GetDirectionalDerivative gives FMI 3.0's sensitivities, in contact
/// (the FMI 2.0 twin numbers its states and derivatives as the FMI 3.0 description does).
/// The FMI 2.0 instance's sensitivities of `unknowns` to the known `k` (seed 1): the column
/// the FMI 3.0 twin is compared with.
fn fmi2_column(inst: &fmu_common::fmi2::Inst2, unknowns: &[u32], k: u32) -> Vec<f64> {
    let mut column = vec![f64::NAN; unknowns.len()];
    let r = unsafe {
        inst.fmu.lib.fmi2GetDirectionalDerivative(
            inst.c,
            unknowns.as_ptr(),
            unknowns.len(),
            [k].as_ptr(),
            1,
            [1.0].as_ptr(),
            column.as_mut_ptr(),
        )
    };
    assert_eq!(r, fmu_common::fmi2::OK, "{}", inst.last_message());
    column
}

#[test]
fn rotor_fmi2_directional_derivatives_are_those_of_fmi3() {
    use fmu_common::fmi2::*;
    let f = Fmu2::load("RotorAMB");
    assert!(f.xml.contains("providesDirectionalDerivative=\"true\""));
    let cb = Fmu2::callbacks();
    let inst = f
        .instantiate_with("me2", fmi2Type_fmi2ModelExchange, &f.guid(), Some(&cb))
        .expect("FMI 2.0 Model Exchange instance");
    let c = inst.c;
    let failure = [45u32];
    let inputs = [0.0, 0.0, 0.5e-3 + 3e-6, 0.01, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(inst.setup(0.0, None), OK);
    unsafe {
        assert_eq!(f.lib.fmi2EnterInitializationMode(c), OK);
        assert_eq!(inst.set(&failure, &[0.0]), OK);
        assert_eq!(f.lib.fmi2ExitInitializationMode(c), OK);
        let mut info = std::mem::zeroed::<fmi2EventInfo>();
        assert_eq!(f.lib.fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(f.lib.fmi2EnterContinuousTimeMode(c), OK);
    }
    assert_eq!(inst.set(&ROTOR_INPUTS, &inputs), OK);
    let fmu3 = Fmu::load("RotorAMB");
    assert_eq!(fmu3.vr("amb.failureTime"), failure[0]);
    let p = rotor_me(&fmu3, 0.0);
    assert_eq!(p.i.set(&ROTOR_INPUTS, &inputs), OK);
    let (s, nf) = p.i.get(&[fmu3.vr("auxBearingA.normalForce")]);
    assert!(s == OK && nf[0] > 0.0, "{nf:?}");
    let unknowns: Vec<u32> = p.der.iter().chain(&p.outputs).copied().collect();
    for &k in &[p.states[1], p.states[25], p.states[48], 3, 4] {
        let s2 = fmi2_column(&inst, &unknowns, k);
        let (r, s3) = p.dd(&unknowns, &[k], &[1.0]);
        assert_eq!(r, OK);
        assert_eq!(s2, s3);
        assert!(s3.iter().any(|&v| v != 0.0));
    }
}

/// RotorAMB: the declared dependencies (FMI 3.0) of every state derivative and output cover
/// every nonzero of a dense probe (each state's and input's column of the exact Jacobian), in
/// contact and levitated with a saturated AMB; each list has its kinds, and the entries
/// declared `discrete` (linear, a factor changing only at events) keep their value from one
/// point to another of the same mode.
#[test]
fn rotor_declared_dependencies_cover_a_dense_probe() {
    let fmu = Fmu::load("RotorAMB");
    let (der, _, outputs) = references(&fmu.xml);
    let mut declared = std::collections::HashMap::new();
    let mut discrete = std::collections::HashSet::new();
    for line in fmu.xml.lines() {
        let l = line.trim();
        if !(l.starts_with("<ContinuousStateDerivative ") || l.starts_with("<Output ")) {
            continue;
        }
        let attr = |a: &str| {
            l.split(&format!(" {a}=\""))
                .nth(1)
                .map(|r| r.split('"').next().unwrap())
        };
        let vr: u32 = attr("valueReference").unwrap().parse().unwrap();
        let deps: Vec<u32> = attr("dependencies")
            .expect("a dependency list")
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        if l.starts_with("<ContinuousStateDerivative ") {
            let kinds: Vec<&str> = attr("dependenciesKind")
                .expect("kinds")
                .split_whitespace()
                .collect();
            assert_eq!(kinds.len(), deps.len());
            for (d, k) in deps.iter().zip(kinds) {
                assert!(k == "discrete" || k == "dependent", "{k}");
                if k == "discrete" {
                    discrete.insert((vr, *d));
                }
            }
        }
        declared.insert(vr, deps);
    }
    let unknowns: Vec<u32> = der.iter().chain(&outputs).copied().collect();
    let mut nonzeros = 0;
    let lib = &fmu.lib;
    for (failure, u) in [
        (
            0.0,
            [
                0.0,
                0.0,
                0.5e-3 + 3e-6,
                0.01,
                -0.5e-3 - 2e-6,
                0.02,
                0.0,
                -0.03,
            ],
        ),
        (1e9, [0.0; 8]),
    ] {
        let p = rotor_me(&fmu, failure);
        let n = p.states.len();
        let mut x = vec![0.0; n];
        unsafe { lib.fmi3GetContinuousStates(p.i.ptr, x.as_mut_ptr(), n) };
        // AMB A's x command beyond its capacity (2600 N), with motion.
        x[n - 6] = 3e4;
        x[25] = 0.01;
        assert_eq!(p.i.set(&ROTOR_INPUTS, &u), OK);
        let mut columns = Vec::new();
        for shift in [0.0, 1e-3] {
            let y: Vec<f64> = x.iter().map(|v| v * (1.0 + shift)).collect();
            p.eval(&y);
            let mut cols = Vec::new();
            for &k in p.states.iter().chain(&ROTOR_INPUTS) {
                let (s, col) = p.dd(&unknowns, &[k], &[1.0]);
                assert_eq!(s, OK);
                cols.push((k, col));
            }
            columns.push(cols);
        }
        for ((k, a), (_, b)) in columns[0].iter().zip(&columns[1]) {
            for (r, u) in unknowns.iter().enumerate() {
                if a[r] != 0.0 {
                    nonzeros += 1;
                    assert!(
                        declared[u].contains(k),
                        "unknown {u} depends on {k}, not declared"
                    );
                }
                if discrete.contains(&(*u, *k)) {
                    assert_eq!(a[r], b[r], "unknown {u} on {k} is declared discrete");
                }
            }
        }
    }
    assert!(
        nonzeros > 2 * der.len(),
        "the probe found {nonzeros} nonzeros"
    );
}

/// FMI 2.0: the same sensitivities as FMI 3.0's through fmi2GetDirectionalDerivative (one
/// column, all derivatives).
#[test]
fn fmi2_directional_derivatives_are_those_of_fmi3() {
    use fmu_common::fmi2::*;
    let f = Fmu2::load("ActiveAuxiliaryBearing");
    assert!(f.xml.contains("providesDirectionalDerivative=\"true\""));
    let cb = Fmu2::callbacks();
    let inst = f
        .instantiate_with("me2", fmi2Type_fmi2ModelExchange, &f.guid(), Some(&cb))
        .expect("FMI 2.0 Model Exchange instance");
    inst.init();
    let c = inst.c;
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let fmu3 = Fmu::load("ActiveAuxiliaryBearing");
    let (der, states, _) = references(&fmu3.xml);
    let i3 = fmu3.instantiate_me("me3").expect("Model Exchange instance");
    i3.init();
    let mut fl = [false; 5];
    let mut next = 0.0;
    let [a, b, cc, d, e] = &mut fl;
    unsafe {
        assert_eq!(f.lib.fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(f.lib.fmi2EnterContinuousTimeMode(c), OK);
        assert_eq!(
            fmu3.lib
                .fmi3UpdateDiscreteStates(i3.ptr, a, b, cc, d, e, &mut next),
            OK
        );
        assert_eq!(fmu3.lib.fmi3EnterContinuousTimeMode(i3.ptr), OK);
    }
    // The FMI 2.0 twin numbers its states and derivatives as the FMI 3.0 description does.
    for &k in &[states[1], states[40]] {
        let s2 = fmi2_column(&inst, &der, k);
        let mut s3 = vec![f64::NAN; der.len()];
        let r = unsafe {
            fmu3.lib.fmi3GetDirectionalDerivative(
                i3.ptr,
                der.as_ptr(),
                der.len(),
                [k].as_ptr(),
                1,
                [1.0].as_ptr(),
                1,
                s3.as_mut_ptr(),
                s3.len(),
            )
        };
        assert_eq!(r, OK);
        assert_eq!(s2, s3);
        assert!(s3.iter().any(|&v| v != 0.0));
    }
}

/// The declared `dependencies` of every state derivative and output (FMI 3.0) cover every
/// nonzero of a dense probe: each state's and input's column of the exact Jacobian, with the
/// controller and the play operator on (which the description's lists include); the lists
/// are sparse but for the lines (a few entries per derivative, 2.7 on average with the full
/// ladder; the lists also cover `line.modeCutoff`'s reduced line, whose rows read the whole
/// line, nl = 21 states, and its two pistons' velocities, and whose pistons read the whole
/// line: at most 8 + nl entries in a list, at most 8 per derivative plus nl + 2 per line row in
/// all), and the outputs list states but no input (no direct feedthrough).
#[test]
fn declared_dependencies_cover_a_dense_probe() {
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    let (der, states, outputs) = references(&fmu.xml);
    let mut declared = std::collections::HashMap::new();
    for line in fmu.xml.lines() {
        let l = line.trim();
        if !(l.starts_with("<ContinuousStateDerivative ") || l.starts_with("<Output ")) {
            continue;
        }
        let attr = |a: &str| {
            l.split(&format!(" {a}=\""))
                .nth(1)
                .map(|r| r.split('"').next().unwrap())
        };
        let vr: u32 = attr("valueReference").unwrap().parse().unwrap();
        let deps: Vec<u32> = attr("dependencies")
            .expect("a dependency list")
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        if let Some(kinds) = attr("dependenciesKind") {
            assert_eq!(kinds.split_whitespace().count(), deps.len());
        }
        declared.insert(vr, deps);
    }
    let inputs: Vec<u32> = (1..=6).collect();
    for o in &outputs {
        assert!(
            declared[o].iter().all(|d| !inputs.contains(d)),
            "output {o} lists an input"
        );
    }
    let total: usize = der.iter().map(|d| declared[d].len()).sum();
    // 2 axes × 2 lines of nl = 11 nodes + 10 branches (the default 4 segments).
    let nl = 21;
    assert!(
        total < 8 * der.len() + 4 * nl * (nl + 2),
        "{total} dependencies for {} derivatives",
        der.len()
    );
    let longest = der.iter().map(|d| declared[d].len()).max().unwrap_or(0);
    assert!(longest <= 8 + nl, "a list of {longest} entries");
    let i = fmu
        .instantiate_me("probe")
        .expect("Model Exchange instance");
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.set_bool(fmu.vr("pid.enabled"), true), OK);
    assert_eq!(i.set_bool(fmu.vr("piezo.hysteresis"), true), OK);
    assert_eq!(i.exit_init(), OK);
    let mut f = [false; 5];
    let mut next = 0.0;
    let [a, b, c, d, e] = &mut f;
    let lib = &fmu.lib;
    assert_eq!(
        unsafe { lib.fmi3UpdateDiscreteStates(i.ptr, a, b, c, d, e, &mut next) },
        OK
    );
    assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(i.ptr) }, OK);
    let p = Probe {
        i,
        der: der.clone(),
        states: states.clone(),
        outputs: outputs.clone(),
    };
    let unknowns: Vec<u32> = der.iter().chain(&outputs).copied().collect();
    let mut nonzeros = 0;
    for &k in states.iter().chain(&inputs) {
        let (s, col) = p.dd(&unknowns, &[k], &[1.0]);
        assert_eq!(s, OK);
        for (u, v) in unknowns.iter().zip(col) {
            if v != 0.0 {
                nonzeros += 1;
                assert!(
                    declared[u].contains(&k),
                    "unknown {u} depends on {k}, not declared"
                );
            }
        }
    }
    assert!(nonzeros > der.len(), "the probe found {nonzeros} nonzeros");
}
