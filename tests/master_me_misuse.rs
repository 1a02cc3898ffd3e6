//! The importer's Model Exchange calls refuse every misuse before it reaches the FMU: the wrong
//! interface, a call in a mode the standard does not allow, a buffer of another size than the
//! model description declares. With RotorAMB (FMI 3.0 and its FMI 2.0 twin) through the
//! library's `Instance`, the life cycle the master drives: Instantiated, Initialization Mode,
//! Event Mode, Continuous-Time Mode.

mod master_support;

use aab_master::{Fmu, Instance, Interface};
use master_support::*;

fn misuse_refused(path: &std::path::Path) {
    let fmu = Fmu::load(path).unwrap();
    let nx = fmu.md().n_continuous_states();
    let nz = fmu.md().event_indicator_count;
    assert!(nx > 0, "{} declares no continuous states", path.display());

    // A Co-Simulation instance has no ME calls; an ME instance takes no DoStep.
    let mut cs =
        Instance::with_interface(fmu.clone(), "cs", false, Interface::CoSimulation).unwrap();
    let e = cs.get_derivatives(&mut vec![0.0; nx]).unwrap_err();
    assert!(
        e.to_string().contains("needs a Model Exchange instance"),
        "{e}"
    );

    let mut me = Instance::with_interface(fmu, "me", false, Interface::ModelExchange).unwrap();
    assert_eq!(me.n_continuous_states(), nx);
    assert_eq!(me.n_event_indicators(), nz);
    let e = me.do_step(0.0, 1e-6, true).unwrap_err();
    assert!(
        e.to_string().contains("cannot take a Co-Simulation step"),
        "{e}"
    );
    // Instantiated: no derivatives, no event mode.
    let e = me.get_derivatives(&mut vec![0.0; nx]).unwrap_err();
    assert!(e.to_string().contains("not allowed in Instantiated"), "{e}");
    me.enter_initialization_mode(0.0, Some(1.0)).unwrap();
    me.exit_initialization_mode().unwrap();
    // Event Mode: states cannot be set, continuous-time calls are refused.
    let e = me.set_continuous_states(&vec![0.0; nx]).unwrap_err();
    assert!(e.to_string().contains("not allowed in Event Mode"), "{e}");
    let e = me.completed_integrator_step(true).unwrap_err();
    assert!(e.to_string().contains("not allowed in Event Mode"), "{e}");
    let info = me.update_discrete_states().unwrap();
    assert!(!info.terminate_simulation);
    me.enter_continuous_time_mode().unwrap();
    let e = me.enter_continuous_time_mode().unwrap_err();
    assert!(
        e.to_string()
            .contains("not allowed in Continuous-Time Mode"),
        "{e}"
    );
    // Sizes: one short, one long, each refused with the declared count.
    let mut x = vec![0.0; nx];
    me.get_continuous_states(&mut x).unwrap();
    for n in [nx - 1, nx + 1] {
        let e = me.get_derivatives(&mut vec![0.0; n]).unwrap_err();
        assert!(e.to_string().contains(&format!("declares {nx}")), "{e}");
        let e = me.set_continuous_states(&vec![0.0; n]).unwrap_err();
        assert!(e.to_string().contains(&format!("declares {nx}")), "{e}");
    }
    let e = me.get_event_indicators(&mut vec![0.0; nz + 1]).unwrap_err();
    assert!(e.to_string().contains(&format!("declares {nz}")), "{e}");
    // And the right sizes work: the instance was never disturbed.
    me.set_time(0.0).unwrap();
    me.set_continuous_states(&x).unwrap();
    let mut dx = vec![f64::NAN; nx];
    me.get_derivatives(&mut dx).unwrap();
    assert!(dx.iter().all(|v| v.is_finite()));
    let mut nominals = vec![0.0; nx];
    me.get_nominals(&mut nominals).unwrap();
    assert!(nominals.iter().all(|v| *v > 0.0));
    me.terminate().unwrap();
}

#[test]
fn model_exchange_misuse_is_refused_fmi3() {
    misuse_refused(&project_fmu("RotorAMB"));
}

#[test]
fn model_exchange_misuse_is_refused_fmi2() {
    misuse_refused(&project_fmu2("RotorAMB"));
}
