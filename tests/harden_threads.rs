//! Threads: many instances of each packed FMU (one loaded library, as a host process would
//! have it), stepped concurrently on separate threads, give bit-identical results to the same
//! instances stepped one after the other. Each instance gets its own input signal, and half
//! way through each run its state goes through GetFMUState / Serialize / Deserialize /
//! SetFMUState, so shared state of any kind (statics, caches, the FMU-state registry, the
//! logger) would show as a difference.

mod fmu_common;
mod harden_common;

use fmu_common::*;
use harden_common::*;

const INSTANCES: usize = 8;
const STEPS: usize = 1500;
const H: f64 = 1e-5;

/// Output bits of every step of one instance.
type Trace = Vec<u64>;

fn run_instance(fmu: &Fmu, k: usize, vars: &[Var]) -> Trace {
    let inputs = float_vars(vars, "input");
    let outputs = float_vars(vars, "output");
    let in_vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
    let scales: Vec<f64> = inputs
        .iter()
        .map(|v| input_scale(v.unit.as_deref()))
        .collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let inst = fmu.instantiate(&format!("inst{k}"));
    inst.init();
    let mut trace = Vec::with_capacity(STEPS * out_vrs.len());
    let mut t = 0.0;
    for n in 0..STEPS {
        let u: Vec<f64> = (0..in_vrs.len())
            .map(|j| drive(k, j, n, scales[j]))
            .collect();
        assert_eq!(inst.set(&in_vrs, &u), OK, "{:?}", inst.messages());
        assert_eq!(inst.step(t, H), OK, "step {n}: {:?}", inst.messages());
        t += H;
        let (s, y) = inst.get(&out_vrs);
        assert_eq!(s, OK);
        trace.extend(y.iter().map(|v| v.to_bits()));
        if n == STEPS / 2 {
            // Round trip through the serialised form into the same instance.
            let st = inst.get_state();
            let bytes = inst.serialize(st);
            assert_eq!(inst.free_state(st), OK);
            let (s, st2) = inst.deserialize(&bytes);
            assert_eq!(s, OK, "{:?}", inst.messages());
            assert_eq!(inst.set_state(st2), OK);
            assert_eq!(inst.free_state(st2), OK);
        }
    }
    trace
}

fn check_fmu(name: &str) {
    let fmu = Fmu::load(name);
    let vars = variables(&fmu.xml);
    assert!(
        !float_vars(&vars, "output").is_empty(),
        "{name}: no outputs"
    );

    let sequential: Vec<Trace> = (0..INSTANCES)
        .map(|k| run_instance(&fmu, k, &vars))
        .collect();
    // The drive differs per instance, so the traces must too: a test that compared identical
    // runs could not see cross-talk.
    assert_ne!(sequential[0], sequential[1], "{name}: inputs had no effect");

    // One thread per instance, all started together.
    let concurrent: Vec<Trace> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..INSTANCES)
            .map(|k| {
                let (fmu, vars) = (&fmu, &vars);
                s.spawn(move || run_instance(fmu, k, vars))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..INSTANCES {
        assert!(
            sequential[k] == concurrent[k],
            "{name}: instance {k} differs between sequential and concurrent runs"
        );
    }

    // And again with the threads in the opposite order of creation, so instances are created,
    // stepped and freed interleaved with the others' lifetimes.
    let reversed: Vec<Trace> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..INSTANCES)
            .rev()
            .map(|k| {
                let (fmu, vars) = (&fmu, &vars);
                s.spawn(move || (k, run_instance(fmu, k, vars)))
            })
            .collect();
        let mut v: Vec<(usize, Trace)> = handles.into_iter().map(|h| h.join().unwrap()).collect();
        v.sort_by_key(|(k, _)| *k);
        v.into_iter().map(|(_, t)| t).collect()
    });
    assert!(
        sequential == reversed,
        "{name}: reversed concurrent run differs"
    );
}

#[test]
fn concurrent_instances_match_sequential_bit_for_bit() {
    for name in fmus() {
        check_fmu(name);
    }
}
