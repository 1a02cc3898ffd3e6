//! ActiveAuxiliaryBearing.fmu misused from C, as an importer would call it (dlopen of the
//! packed binary): every bad call answers fmi3Error (or fmi3Discard) with a log message,
//! nothing crashes, and the instance goes on working where the standard allows.

mod fmu_common;
use fmu_common::*;

const NAME: &str = "ActiveAuxiliaryBearing";

#[test]
fn token_mismatch_gives_null_and_a_message() {
    let fmu = Fmu::load(NAME);
    assert!(fmu.instantiate_with("a", "{not-the-token}", true).is_none());
    let log = LAST_FAILED.lock().unwrap();
    assert!(
        log.iter()
            .any(|m| m.0 == ERROR && m.2.contains("instantiation token")),
        "{log:?}"
    );
}

#[test]
fn null_instance_name_and_token_are_refused_without_crash() {
    let fmu = Fmu::load(NAME);
    let token = c(&fmu.token());
    let p = unsafe {
        fmu.lib.fmi3InstantiateCoSimulation(
            std::ptr::null(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(p.is_null());
    let name = c("a");
    let p = unsafe {
        fmu.lib.fmi3InstantiateCoSimulation(
            name.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(p.is_null());
    // NULL instance pointer into every kind of call: an error, no crash.
    unsafe {
        assert_eq!(
            fmu.lib.fmi3ExitInitializationMode(std::ptr::null_mut()),
            ERROR
        );
        let (mut a, mut b, mut c2, mut t) = (false, false, false, 0.0);
        assert_eq!(
            fmu.lib.fmi3DoStep(
                std::ptr::null_mut(),
                0.0,
                1e-5,
                true,
                &mut a,
                &mut b,
                &mut c2,
                &mut t
            ),
            ERROR
        );
        fmu.lib.fmi3FreeInstance(std::ptr::null_mut());
    }
}

/// The bearing offers Model Exchange: an instance is made, with the declared counts (its calls
/// and their misuse: tests/fmu_model_exchange.rs).
#[test]
fn model_exchange_is_offered() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate_me("a").expect("a Model Exchange instance");
    let (mut nx, mut nz) = (0usize, 0usize);
    unsafe {
        assert_eq!(fmu.lib.fmi3GetNumberOfContinuousStates(i.ptr, &mut nx), OK);
        assert_eq!(fmu.lib.fmi3GetNumberOfEventIndicators(i.ptr, &mut nz), OK);
    }
    assert_eq!((nx, nz), (108, 64));
}

#[test]
fn illegal_call_sequences_are_refused_and_the_instance_goes_on() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("a");
    let x = fmu.vr("displacement.x");
    // Step, get and exit before initialisation.
    assert_eq!(i.step(0.0, 1e-5), ERROR);
    assert!(
        i.last_message().contains("fmi3DoStep"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.get(&[x]).0, ERROR);
    assert_eq!(i.exit_init(), ERROR);
    assert_eq!(unsafe { fmu.lib.fmi3Terminate(i.ptr) }, ERROR);
    // Then the proper sequence still works.
    i.init();
    assert_eq!(i.enter_init(0.0), ERROR);
    assert_eq!(i.step(0.0, 1e-5), OK);
    // Fixed parameter in Step Mode.
    let ks = fmu.vr("seal.stiffness");
    assert_eq!(i.set(&[ks], &[2e6]), ERROR);
    assert!(i.last_message().contains("seal.stiffness"));
    assert_eq!(i.step(1e-5, 1e-5), OK);
    assert_eq!(unsafe { fmu.lib.fmi3Terminate(i.ptr) }, OK);
    assert_eq!(i.step(2e-5, 1e-5), ERROR);
    assert_eq!(i.get(&[x]).0, OK);
    // Reset from Terminated, and a second life.
    assert_eq!(unsafe { fmu.lib.fmi3Reset(i.ptr) }, OK);
    i.init();
    assert_eq!(i.step(0.0, 1e-5), OK);
    // A Model Exchange function on a Co-Simulation instance, and a capability we do not
    // declare.
    assert_eq!(unsafe { fmu.lib.fmi3EnterEventMode(i.ptr) }, ERROR);
    assert!(
        i.last_message().contains("made for Co-Simulation"),
        "{}",
        i.last_message()
    );
    assert_eq!(unsafe { fmu.lib.fmi3EnterConfigurationMode(i.ptr) }, ERROR);
    assert_eq!(i.step(1e-5, 1e-5), OK);
}

#[test]
fn bad_value_references_lengths_nulls_and_values() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("a");
    i.init();
    let f = fmu.vr("contactForce.x");
    let x = fmu.vr("displacement.x");
    assert_eq!(i.set(&[9999], &[1.0]), ERROR);
    assert!(i.last_message().contains("9999"));
    assert_eq!(i.get(&[9999]).0, ERROR);
    // nValues that does not match.
    let v = [1.0, 2.0];
    let s = unsafe { fmu.lib.fmi3SetFloat64(i.ptr, &f, 1, v.as_ptr(), 2) };
    assert_eq!(s, ERROR);
    assert!(i.last_message().contains("nValues"));
    // NULL arrays with non-zero lengths.
    let s = unsafe {
        fmu.lib
            .fmi3SetFloat64(i.ptr, std::ptr::null(), 1, v.as_ptr(), 1)
    };
    assert_eq!(s, ERROR);
    let s = unsafe {
        fmu.lib
            .fmi3GetFloat64(i.ptr, &x, 1, std::ptr::null_mut(), 1)
    };
    assert_eq!(s, ERROR);
    assert!(i.last_message().contains("NULL"));
    // A Boolean through the Float64 call, and a Float64 through Int32.
    let en = fmu.vr("pid.enabled");
    assert_eq!(i.get(&[en]).0, ERROR);
    let mut n = 0i32;
    assert_eq!(
        unsafe { fmu.lib.fmi3GetInt32(i.ptr, &x, 1, &mut n, 1) },
        ERROR
    );
    // Types the FMU has none of.
    let mut u = 0u8;
    assert_eq!(
        unsafe { fmu.lib.fmi3GetUInt8(i.ptr, &x, 1, &mut u, 1) },
        ERROR
    );
    // NaN and infinite inputs: refused, the last good value stays.
    assert_eq!(i.set(&[f], &[100.0]), OK);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(i.set(&[f], &[bad]), ERROR);
        assert!(i.last_message().contains("contactForce.x"));
    }
    assert_eq!(i.get(&[f]).1[0], 100.0);
    // Non-positive, NaN steps and a wrong communication point.
    assert_eq!(i.step(0.0, 0.0), ERROR);
    assert_eq!(i.step(0.0, -1e-5), ERROR);
    assert_eq!(i.step(0.0, f64::NAN), ERROR);
    assert_eq!(i.step(0.5, 1e-5), ERROR);
    assert!(i.last_message().contains("currentCommunicationPoint"));
    // And it still steps, to finite outputs.
    assert_eq!(i.step(0.0, 1e-5), OK);
    let (s, y) = i.get(&[x]);
    assert_eq!(s, OK);
    assert!(y[0].is_finite());
    // Bad FMU-state pointers.
    let mut junk = 0u64;
    assert_eq!(i.set_state(&mut junk as *mut u64 as fmi3FMUState), ERROR);
    assert_eq!(i.set_state(std::ptr::null_mut()), ERROR);
    assert_eq!(i.deserialize(b"not a state at all").0, ERROR);
    assert_eq!(i.step(1e-5, 1e-5), OK);
}

#[test]
fn parameter_outside_its_range_is_refused_at_set_and_at_exit_initialization() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("a");
    let mass = fmu.vr("bearing.mass");
    for bad in [0.0, -1.0, f64::NAN, 1e9] {
        assert_eq!(i.set(&[mass], &[bad]), ERROR);
        let m = i.last_message();
        assert!(m.contains("bearing.mass"), "{m}");
    }
    // Each within its own bounds, together impossible: outer diameter below inner.
    let d_o = fmu.vr("line.external.outerDiameter");
    assert_eq!(i.set(&[d_o], &[2e-3]), OK);
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.exit_init(), ERROR);
    let m = i.last_message();
    assert!(m.contains("line.external.outerDiameter"), "{m}");
    // Corrected, it goes on.
    assert_eq!(i.set(&[d_o], &[4.8e-3]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.step(0.0, 1e-5), OK);
}

#[test]
fn nothing_is_logged_with_logging_off() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate_with("quiet", &fmu.token(), false).unwrap();
    i.init();
    for k in 0..10 {
        assert_eq!(i.step(k as f64 * 1e-5, 1e-5), OK);
    }
    assert!(i.messages().is_empty(), "{:?}", i.messages());
}

#[test]
fn debug_logging_categories_are_checked() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("a");
    let good = [c("logEvents")];
    let ptrs: Vec<_> = good.iter().map(|s| s.as_ptr()).collect();
    assert_eq!(
        unsafe { fmu.lib.fmi3SetDebugLogging(i.ptr, true, 1, ptrs.as_ptr()) },
        OK
    );
    let bad = [c("noSuchCategory")];
    let ptrs: Vec<_> = bad.iter().map(|s| s.as_ptr()).collect();
    assert_eq!(
        unsafe { fmu.lib.fmi3SetDebugLogging(i.ptr, true, 1, ptrs.as_ptr()) },
        ERROR
    );
    assert_eq!(
        unsafe {
            fmu.lib
                .fmi3SetDebugLogging(i.ptr, true, 1, std::ptr::null())
        },
        ERROR
    );
}

/// Every single-byte corruption of a serialized state, at every position and with two flip
/// patterns, is refused with a message: the checksum catches each one (FNV-1a's steps are
/// bijections, `crates/fmi-export/src/hash.rs`), and the instance goes on.
#[test]
fn every_single_byte_corruption_of_a_serialized_state_is_refused() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("corrupt");
    i.init();
    let f = fmu.vr("contactForce.y");
    assert_eq!(i.set(&[f], &[-1500.0]), OK);
    for k in 0..30 {
        assert_eq!(i.step(k as f64 * 1e-5, 1e-5), OK);
    }
    let s = i.get_state();
    let bytes = i.serialize(s);
    let (st, good) = i.deserialize(&bytes);
    assert_eq!(st, OK);
    assert_eq!(i.free_state(good), OK);
    for pos in 0..bytes.len() {
        for flip in [0x01u8, 0xff] {
            let mut bad = bytes.clone();
            bad[pos] ^= flip;
            let (st, p) = i.deserialize(&bad);
            assert_eq!(st, ERROR, "byte {pos} ^ {flip:#x} accepted");
            assert!(p.is_null());
        }
    }
    assert!(
        i.last_message().contains("FMU state"),
        "{}",
        i.last_message()
    );
    // Truncated at every length: refused too.
    for n in 0..bytes.len() {
        assert_eq!(i.deserialize(&bytes[..n]).0, ERROR, "{n} bytes");
    }
    assert_eq!(i.step(30e-5, 1e-5), OK);
}
