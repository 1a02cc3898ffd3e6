//! Bad parameters, from the model description of each packed FMU: every Float64 and Int32
//! parameter with bounds is accepted at its min and at its max (the instance then
//! initialises and steps to finite outputs), and refused beyond them, at zero and below where
//! its minimum is positive, and at NaN and ±inf: at `fmi3Set*` with a message naming the
//! variable and both bounds, or at `fmi3ExitInitializationMode` for combinations that only
//! the model can judge. After each refusal the value is unchanged and the instance, once
//! corrected, initialises and steps.

mod fmu_common;
mod harden_common;

use fmu_common::*;
use harden_common::*;

const H: f64 = 1e-5;

/// Bounds that the parameter alone may take but that the model refuses at
/// `fmi3ExitInitializationMode` with its partners at their defaults (found by this test,
/// docs/hardening.md). With the partner values listed the bound is accepted and steps; with
/// none listed no partner value allows it: an outer pipe diameter at its declared minimum can
/// never exceed the inner diameter, whose minimum is the same; a hysteresis half-width at its
/// declared maximum is never below v_max / 2. A partner that is a Boolean takes 0 as false. For
/// each, the refusal must come with a message
/// naming a variable, and the corrected instance must work.
type Partners = &'static [(&'static str, f64)];
const CROSS_CONSTRAINED: &[(&str, &str, Bound, Partners)] = &[
    (
        "ActiveAuxiliaryBearing",
        "line.internal.outerDiameter",
        Bound::Min,
        &[],
    ),
    (
        "ActiveAuxiliaryBearing",
        "line.external.outerDiameter",
        Bound::Min,
        &[],
    ),
    (
        "ActiveAuxiliaryBearing",
        "piezo.hysteresisWidth",
        Bound::Max,
        &[],
    ),
    (
        "ActiveAuxiliaryBearing",
        "line.internal.innerDiameter",
        Bound::Max,
        &[("line.internal.outerDiameter", 0.2)],
    ),
    (
        "ActiveAuxiliaryBearing",
        "line.external.innerDiameter",
        Bound::Max,
        &[("line.external.outerDiameter", 0.2)],
    ),
    (
        "ActiveAuxiliaryBearing",
        "piezo.maxVoltage",
        Bound::Min,
        &[("piezo.hysteresisWidth", 0.0)],
    ),
    // The reduced line and the cavity model do not combine (docs/physics.md section 12);
    // a partner of 0 is the Boolean false.
    (
        "ActiveAuxiliaryBearing",
        "line.modeCutoff",
        Bound::Max,
        &[("line.cavitation", 0.0)],
    ),
];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Bound {
    Min,
    Max,
}

fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

fn e(x: f64) -> String {
    format!("{x:e}")
}

/// Leaves Initialization Mode and steps a few times with a small drive; panics with the
/// FMU's messages on any failure.
fn finish_and_step(inst: &Inst<'_>, vars: &[Var], what: &str) {
    assert_eq!(inst.exit_init(), OK, "{what}: {:?}", inst.messages());
    step_some(inst, vars, what);
}

/// Steps an instance in Step Mode twenty times; the outputs must stay finite.
fn step_some(inst: &Inst<'_>, vars: &[Var], what: &str) {
    let inputs = float_vars(vars, "input");
    let outputs: Vec<u32> = float_vars(vars, "output").iter().map(|v| v.vr).collect();
    let mut t = 0.0;
    for n in 0..20 {
        let u: Vec<f64> = inputs
            .iter()
            .enumerate()
            .map(|(j, v)| drive(0, j, n, 0.1 * input_scale(v.unit.as_deref())))
            .collect();
        let vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
        assert_eq!(inst.set(&vrs, &u), OK, "{what}: {:?}", inst.messages());
        // A step may end with fmi3Warning where a parameter at its bound leaves the model's
        // validity (zero preload: a line reaches zero pressure); it completes, with a message.
        let s = inst.step(t, H);
        assert!(
            s == OK || s == fmi3Status_fmi3Warning,
            "{what}: step {n}: status {s}: {:?}",
            inst.messages()
        );
        if s == fmi3Status_fmi3Warning {
            assert!(
                inst.messages().iter().any(|m| m.contains("fmi3DoStep")),
                "{what}: a warning without a message"
            );
        }
        t += H;
    }
    let (s, y) = inst.get(&outputs);
    assert_eq!(s, OK);
    assert!(
        y.iter().all(|v| v.is_finite()),
        "{what}: outputs {y:?} not finite"
    );
}

fn set_one(inst: &Inst<'_>, v: &Var, x: f64) -> fmi3Status {
    if v.ty == "Boolean" {
        inst.set_bool(v.vr, x != 0.0)
    } else if v.ty == "Int32" {
        let xi = x as i32;
        unsafe { inst.fmu.lib.fmi3SetInt32(inst.ptr, &v.vr, 1, &xi, 1) }
    } else {
        inst.set(&[v.vr], &[x])
    }
}

fn get_one(inst: &Inst<'_>, v: &Var) -> f64 {
    if v.ty == "Int32" {
        let mut out = 0i32;
        let s = unsafe { inst.fmu.lib.fmi3GetInt32(inst.ptr, &v.vr, 1, &mut out, 1) };
        assert_eq!(s, OK);
        f64::from(out)
    } else {
        let (s, y) = inst.get(&[v.vr]);
        assert_eq!(s, OK);
        y[0]
    }
}

/// The values beyond the bounds that must be refused at set.
fn bad_values(v: &Var) -> Vec<f64> {
    let (min, max) = (v.min.unwrap(), v.max.unwrap());
    let mut out = Vec::new();
    if v.ty == "Int32" {
        out.extend([
            min - 1.0,
            max + 1.0,
            f64::from(i32::MIN),
            f64::from(i32::MAX),
        ]);
        if min > 0.0 {
            out.extend([0.0, -1.0]);
        }
        out.retain(|x| *x < min || *x > max);
        return out;
    }
    out.extend([
        next_down(min),
        next_up(max),
        min - min.abs() - 1.0,
        2.0 * max.abs() + 1.0,
    ]);
    if min > 0.0 {
        // Zero and negative masses, stiffnesses, lengths: physics forbids them.
        out.extend([0.0, -0.0, -min, -1.0, -f64::MAX]);
    } else if min == 0.0 {
        out.extend([-1.0, -f64::MIN_POSITIVE]);
    }
    out.retain(|x| *x < min || *x > max);
    out
}

fn check_parameter(fmu: &Fmu, name: &str, vars: &[Var], v: &Var) {
    let (min, max) = (v.min.unwrap(), v.max.unwrap());
    let inst = fmu.instantiate(&format!("p-{}", v.name));
    assert_eq!(inst.enter_init(0.0), OK);
    let start = get_one(&inst, v);

    // Refused at set: the value is unchanged, the message names the variable and its bounds.
    let mut refused: Vec<f64> = bad_values(v);
    if v.ty == "Float64" {
        refused.extend([f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
    }
    for &x in &refused {
        inst.clear_log();
        assert_eq!(
            set_one(&inst, v, x),
            ERROR,
            "{name}: {} = {x:e} was accepted (bounds [{min:e}, {max:e}])",
            v.name
        );
        let m = inst.last_message();
        let (lo, hi) = if v.ty == "Int32" {
            ((min as i32).to_string(), (max as i32).to_string())
        } else {
            (e(min), e(max))
        };
        assert!(
            m.contains(&v.name) && m.contains(&lo) && m.contains(&hi),
            "{name}: message for {} = {x:e} does not name the variable and its bounds \
             [{lo}, {hi}]: {m:?}",
            v.name
        );
        assert_eq!(
            get_one(&inst, v).to_bits(),
            start.to_bits(),
            "{}: refused value was written",
            v.name
        );
    }
    // Corrected (still the start value): initialises and steps.
    finish_and_step(&inst, vars, &format!("{name}: {} after refusals", v.name));

    // At each bound: accepted at set; initialises and steps, or for a known cross-constrained
    // bound is refused at exit with a message naming the variable and works once corrected.
    for (bound, x) in [(Bound::Min, min), (Bound::Max, max)] {
        assert_eq!(unsafe { fmu.lib.fmi3Reset(inst.ptr) }, OK);
        assert_eq!(inst.enter_init(0.0), OK);
        inst.clear_log();
        assert_eq!(
            set_one(&inst, v, x),
            OK,
            "{name}: {} = {x:e} ({bound:?}) refused: {:?}",
            v.name,
            inst.messages()
        );
        assert_eq!(get_one(&inst, v).to_bits(), x.to_bits());
        let what = format!("{name}: {} = {x:e} ({bound:?})", v.name);
        let cross = CROSS_CONSTRAINED
            .iter()
            .find(|(f, n, b, _)| *f == name && *n == v.name && *b == bound);
        if let Some((_, _, _, partners)) = cross {
            let s = inst.exit_init();
            if s == OK {
                continue; // the model has since learnt to accept it: also fine
            }
            assert_eq!(s, ERROR, "{what}");
            let m = inst.last_message();
            assert!(
                vars.iter()
                    .any(|p| p.causality == "parameter" && m.contains(&format!(" {} = ", p.name))),
                "{what}: message names no parameter: {m:?}"
            );
            if partners.is_empty() {
                assert_eq!(set_one(&inst, v, start), OK);
                finish_and_step(&inst, vars, &format!("{what}, corrected"));
            } else {
                for (pn, px) in *partners {
                    let p = vars.iter().find(|p| p.name == *pn).unwrap();
                    assert_eq!(set_one(&inst, p, *px), OK, "{what}: partner {pn}");
                }
                finish_and_step(&inst, vars, &format!("{what} with {partners:?}"));
            }
        } else if name == "ActiveAuxiliaryBearing" {
            finish_and_step(&inst, vars, &what);
        } else {
            // RotorAMB (another engineer's, in progress) refuses several single bounds as a
            // combination (closed loop unstable, clearance order): docs/hardening.md. Here a
            // refusal must be an error with a message, and the corrected instance must work.
            let s = inst.exit_init();
            if s == OK {
                step_some(&inst, vars, &what);
            } else {
                assert_eq!(s, ERROR, "{what}");
                eprintln!("note: {what} refused: {}", inst.last_message());
                assert_eq!(set_one(&inst, v, start), OK);
                finish_and_step(&inst, vars, &format!("{what}, corrected"));
            }
        }
    }
}

fn check_fmu(name: &str) {
    let fmu = Fmu::load(name);
    let vars = variables(&fmu.xml);
    let params: Vec<&Var> = vars
        .iter()
        .filter(|v| {
            v.causality == "parameter"
                && (v.ty == "Float64" || v.ty == "Int32")
                && v.min.is_some()
                && v.max.is_some()
        })
        .collect();
    assert!(
        params.len() >= 5,
        "{name}: only {} parameters",
        params.len()
    );
    // Every parameter is checked even after a failure, so one run lists them all.
    let failures: Vec<String> = params
        .iter()
        .filter_map(|v| {
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                check_parameter(&fmu, name, &vars, v)
            }))
            .err()
            .map(|e| {
                e.downcast_ref::<String>()
                    .cloned()
                    .unwrap_or_else(|| format!("{}: panic", v.name))
            })
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_parameter_is_accepted_at_its_bounds_and_refused_beyond() {
    for name in fmus() {
        check_fmu(name);
    }
}

/// A combination that each value alone passes but the physics forbids (outer pipe diameter
/// not above the inner one) is refused at `fmi3ExitInitializationMode`, naming the variable;
/// the instance stays in Initialization Mode and works once corrected.
#[test]
fn cross_parameter_refusal_at_exit_names_the_variable() {
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    let vars = variables(&fmu.xml);
    let inner = vars
        .iter()
        .find(|v| v.name == "line.external.innerDiameter")
        .unwrap();
    let outer = vars
        .iter()
        .find(|v| v.name == "line.external.outerDiameter")
        .unwrap();
    let inst = fmu.instantiate("cross");
    assert_eq!(inst.enter_init(0.0), OK);
    let d_in = get_one(&inst, inner);
    let d_out = get_one(&inst, outer);
    assert_eq!(set_one(&inst, outer, 0.5 * d_in), OK);
    assert_eq!(inst.exit_init(), ERROR);
    let m = inst.last_message();
    assert!(
        m.contains("line.external.outerDiameter") && m.contains("inner diameter"),
        "{m:?}"
    );
    // Still in Initialization Mode: a step is refused, a correction accepted.
    assert_eq!(inst.step(0.0, H), ERROR);
    assert_eq!(set_one(&inst, outer, d_out), OK);
    finish_and_step(&inst, &vars, "corrected outer diameter");
}
