//! A panic inside the FMU never reaches the host: forced with AAB_FMU_TEST_PANIC (read at
//! instantiation), it is caught, logged, answered with fmi3Error, and the instance can be
//! reset or freed. Its own test binary, because the variable is process-wide.

mod fmu_common;
use fmu_common::*;

#[test]
fn forced_panic_in_do_step_is_caught_and_logged() {
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    std::env::set_var("AAB_FMU_TEST_PANIC", "fmi3DoStep");
    let i = fmu.instantiate("panicky");
    std::env::remove_var("AAB_FMU_TEST_PANIC");
    i.init();
    assert_eq!(i.step(0.0, 1e-5), ERROR);
    let m = i.last_message();
    assert!(m.contains("panic") && m.contains("fmi3DoStep"), "{m}");
    // After an internal error the instance is Failed: only reset/free/set-state go on.
    let x = fmu.vr("displacement.x");
    assert_eq!(i.get(&[x]).0, ERROR);
    assert_eq!(unsafe { fmu.lib.fmi3Reset(i.ptr) }, OK);
    // An instance made without the variable is unaffected.
    let j = fmu.instantiate("calm");
    j.init();
    assert_eq!(j.step(0.0, 1e-5), OK);
}
