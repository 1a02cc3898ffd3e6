//! The measurement driver of `scripts/bench.sh` (not a criterion bench; `harness = false`).
//! Calls the FMUs' C ABI directly from a tight loop, with nothing else in the loop, so that
//! its time is the time spent inside the FMU calls of a run; the master's own overhead is a
//! master's wall time per step minus this.
//!
//! `cargo bench --bench probe -- COMMAND ARGS`, output `key value` lines on stdout:
//! - `single FMU H STOP [NAME=VALUE]...`: instantiate, set, initialise, then STOP/H times
//!   { fmi3DoStep, fmi3GetFloat64 of every output } (what `aab simulate` and fmpy do per step
//!   for one FMU without connections);
//! - `coupled ROTOR BEARING H STOP`: the rotor drop's call sequence (Gauss-Seidel, failure at
//!   0.01 s, PID on), per step: rotor {set 8, step, get 4}, each bearing {set 2, step, get 4};
//! - `snapshot FMU`: `fmi3SerializedFMUStateSize` after initialisation and one step;
//! - `memory FMU N`: resident memory before and after N initialised instances that took a step.

use std::ffi::{c_void, CString};
use std::path::Path;
use std::time::Instant;

use aab_master::{Causality, Unpacked, VarType};
use fmi_sys::fmi3 as sys;

struct Lib {
    b: sys::Fmi3Binding,
    un: Unpacked,
}

impl Lib {
    fn open(path: &Path) -> Lib {
        let un = Unpacked::open(path).expect("unpack");
        let so = un.root.join(un.binary_relative());
        // SAFETY: loading the FMU's library is what importing it means.
        let b = unsafe { sys::Fmi3Binding::new(&so) }.expect("dlopen");
        Lib { b, un }
    }
    fn vr(&self, name: &str) -> u32 {
        self.un
            .md
            .variable(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    }
    fn float_outputs(&self) -> Vec<u32> {
        self.un
            .md
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Float64)
            .map(|v| v.value_reference)
            .collect()
    }
    /// Instantiate, set values (Float64, Int32 or Boolean, by the variable's type), initialise.
    fn start(&self, sets: &[(String, String)], stop: f64) -> sys::fmi3Instance {
        let name = CString::new("probe").unwrap();
        let token = CString::new(self.un.md.instantiation_token.as_str()).unwrap();
        let res = CString::new(format!("file://{}/resources/", self.un.root.display())).unwrap();
        // SAFETY: valid strings for the call; no callbacks.
        let i = unsafe {
            self.b.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut::<c_void>(),
                None,
                None,
            )
        };
        assert!(!i.is_null(), "instantiation failed");
        for (n, v) in sets {
            let var = self
                .un
                .md
                .variable(n)
                .unwrap_or_else(|| panic!("no variable {n}"));
            let vr = var.value_reference;
            // SAFETY: one value at valid pointers.
            let s = unsafe {
                match var.ty {
                    VarType::Boolean => {
                        let x = v == "true";
                        self.b.fmi3SetBoolean(i, &vr, 1, &x, 1)
                    }
                    VarType::Int32 => {
                        let x: i32 = v.parse().expect("an integer");
                        self.b.fmi3SetInt32(i, &vr, 1, &x, 1)
                    }
                    _ => {
                        let x: f64 = v.parse().expect("a number");
                        self.b.fmi3SetFloat64(i, &vr, 1, &x, 1)
                    }
                }
            };
            assert_eq!(s, sys::fmi3Status_fmi3OK, "set {n}");
        }
        // SAFETY: valid instance.
        unsafe {
            assert_eq!(
                self.b
                    .fmi3EnterInitializationMode(i, false, 0.0, 0.0, true, stop),
                sys::fmi3Status_fmi3OK
            );
            assert_eq!(self.b.fmi3ExitInitializationMode(i), sys::fmi3Status_fmi3OK);
        }
        i
    }
    fn step(&self, i: sys::fmi3Instance, t: f64, h: f64) {
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: valid instance, out-pointers to locals.
        let s = unsafe {
            self.b
                .fmi3DoStep(i, t, h, true, &mut e, &mut term, &mut early, &mut last)
        };
        assert_eq!(s, sys::fmi3Status_fmi3OK, "fmi3DoStep at t={t}");
    }
    fn get(&self, i: sys::fmi3Instance, vrs: &[u32], out: &mut [f64]) {
        // SAFETY: buffers of matching length.
        let s = unsafe {
            self.b
                .fmi3GetFloat64(i, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        assert_eq!(s, sys::fmi3Status_fmi3OK);
    }
    fn set(&self, i: sys::fmi3Instance, vrs: &[u32], v: &[f64]) {
        // SAFETY: buffers of matching length.
        let s = unsafe {
            self.b
                .fmi3SetFloat64(i, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
        };
        assert_eq!(s, sys::fmi3Status_fmi3OK);
    }
    fn free(&self, i: sys::fmi3Instance) {
        // SAFETY: valid instance, freed once.
        unsafe {
            self.b.fmi3Terminate(i);
            self.b.fmi3FreeInstance(i);
        }
    }
}

/// The communication points the masters use: t_n = t0 + n h, step t_{n+1} - t_n.
fn grid(h: f64, stop: f64) -> usize {
    (stop / h).round() as usize
}

fn single(args: &[String]) {
    let lib = Lib::open(Path::new(&args[0]));
    let h: f64 = args[1].parse().unwrap();
    let stop: f64 = args[2].parse().unwrap();
    let sets: Vec<(String, String)> = args[3..]
        .iter()
        .map(|a| {
            let (n, v) = a.split_once('=').expect("NAME=VALUE");
            (n.to_string(), v.to_string())
        })
        .collect();
    let i = lib.start(&sets, stop);
    let outs = lib.float_outputs();
    let mut buf = vec![0.0; outs.len()];
    let n = grid(h, stop);
    let t0 = Instant::now();
    let mut t = 0.0;
    for k in 1..=n {
        let next = k as f64 * h;
        lib.step(i, t, next - t);
        lib.get(i, &outs, &mut buf);
        t = next;
    }
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "steps {n}\nfmu_seconds {dt:.6}\nfmu_us_per_step {:.4}",
        dt / n as f64 * 1e6
    );
    lib.free(i);
}

fn coupled(args: &[String]) {
    let rl = Lib::open(Path::new(&args[0]));
    let bl = Lib::open(Path::new(&args[1]));
    let h: f64 = args[2].parse().unwrap();
    let stop: f64 = args[3].parse().unwrap();
    let r = rl.start(&[("amb.failureTime".into(), "0.01".into())], stop);
    let bs = [
        bl.start(&[("pid.enabled".into(), "true".into())], stop),
        bl.start(&[("pid.enabled".into(), "true".into())], stop),
    ];
    let mut r_in = Vec::new();
    let mut r_out = Vec::new();
    for b in ["A", "B"] {
        for q in ["displacement", "velocity"] {
            for ax in ["x", "y"] {
                r_in.push(rl.vr(&format!("auxBearing{b}.{q}.{ax}")));
            }
        }
        for ax in ["x", "y"] {
            r_out.push(rl.vr(&format!("auxBearing{b}.contactForce.{ax}")));
        }
    }
    let b_in = [bl.vr("contactForce.x"), bl.vr("contactForce.y")];
    let b_out = [
        bl.vr("displacement.x"),
        bl.vr("displacement.y"),
        bl.vr("velocity.x"),
        bl.vr("velocity.y"),
    ];
    let mut rv = [0.0; 8];
    let mut fc = [0.0; 4];
    let mut bv = [0.0; 4];
    let n = grid(h, stop);
    let t0 = Instant::now();
    let mut t = 0.0;
    for k in 1..=n {
        let next = k as f64 * h;
        rl.set(r, &r_in, &rv);
        rl.step(r, t, next - t);
        rl.get(r, &r_out, &mut fc);
        for (j, &b) in bs.iter().enumerate() {
            bl.set(b, &b_in, &fc[2 * j..2 * j + 2]);
            bl.step(b, t, next - t);
            bl.get(b, &b_out, &mut bv);
            // rotor inputs: displacement x, y, velocity x, y of this bearing
            rv[4 * j..4 * j + 4].copy_from_slice(&bv);
        }
        t = next;
    }
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "steps {n}\nfmu_seconds {dt:.6}\nfmu_us_per_step {:.4}",
        dt / n as f64 * 1e6
    );
    rl.free(r);
    for b in bs {
        bl.free(b);
    }
}

fn snapshot(args: &[String]) {
    let lib = Lib::open(Path::new(&args[0]));
    let i = lib.start(&[], 1.0);
    lib.step(i, 0.0, 1e-6);
    let mut st: sys::fmi3FMUState = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: valid instance; st owned by it.
    unsafe {
        assert_eq!(lib.b.fmi3GetFMUState(i, &mut st), sys::fmi3Status_fmi3OK);
        assert_eq!(
            lib.b.fmi3SerializedFMUStateSize(i, st, &mut size),
            sys::fmi3Status_fmi3OK
        );
        lib.b.fmi3FreeFMUState(i, &mut st);
    }
    println!("snapshot_bytes {size}");
    lib.free(i);
}

fn rss_kib() -> (u64, u64) {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |k: &str| {
        s.lines()
            .find(|l| l.starts_with(k))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

fn memory(args: &[String]) {
    let lib = Lib::open(Path::new(&args[0]));
    let n: usize = args[1].parse().unwrap();
    // One instance first, so that code pages and one-time tables are not counted.
    let first = lib.start(&[], 1.0);
    lib.step(first, 0.0, 1e-6);
    let (rss0, _) = rss_kib();
    let mut v = Vec::new();
    for _ in 0..n {
        let i = lib.start(&[], 1.0);
        lib.step(i, 0.0, 1e-6);
        v.push(i);
    }
    let (rss1, hwm) = rss_kib();
    println!(
        "rss_before_kib {rss0}\nrss_after_kib {rss1}\npeak_rss_kib {hwm}\nkib_per_instance {:.1}",
        (rss1 as f64 - rss0 as f64) / n as f64
    );
    for i in v {
        lib.free(i);
    }
    lib.free(first);
}

fn main() {
    // cargo bench passes `--bench`; drop it and anything else starting with `--`.
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    match args.first().map(String::as_str) {
        Some("single") => single(&args[1..]),
        Some("coupled") => coupled(&args[1..]),
        Some("snapshot") => snapshot(&args[1..]),
        Some("memory") => memory(&args[1..]),
        _ => {
            eprintln!("usage: probe single|coupled|snapshot|memory ...");
            std::process::exit(2);
        }
    }
}
