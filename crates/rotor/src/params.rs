//! Parameters of the RotorAMB model: one flat struct whose fields map 1:1 to the FMU
//! parameter names (see [`PARAMETERS`] for name, unit, default and physical bounds).

use crate::RotorError;

/// Standard gravity [m/s²] (used for the default of `gravity` and the shock bounds).
pub const G0: f64 = 9.80665;

pub use aab_param_spec::ParamSpec;

macro_rules! rotor_params {
    ($( $(#[doc = $doc:literal])* $field:ident : $name:literal, $unit:literal, $default:expr, [$min:expr, $max:expr]; )*) => {
        /// All parameters of the rotor / AMB / contact model.
        ///
        /// `Default` gives the paper's values where it states them and documented choices
        /// elsewhere (see `docs/rotor.md`). Every field is an `f64` in SI units; the FMU
        /// parameter of the same meaning is listed in [`PARAMETERS`] with its bounds.
        #[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        pub struct RotorParams {
            $( $(#[doc = $doc])* pub $field: f64, )*
        }

        impl Default for RotorParams {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        /// Name, unit, default and physical bounds of every parameter, in declaration order.
        pub const PARAMETERS: &[ParamSpec] = &[
            $( ParamSpec {
                name: $name,
                field: stringify!($field),
                unit: $unit,
                default: $default,
                min: $min,
                max: $max,
                description: concat!($($doc, "\n"),*),
            }, )*
        ];

        impl RotorParams {
            /// Value of the parameter with FMU name `name` (e.g. `"amb.kp"`).
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( $name => Some(self.$field), )*
                    _ => None,
                }
            }

            /// Set the parameter with FMU name `name`. Does not validate: call
            /// [`RotorParams::validate`] afterwards.
            pub fn set(&mut self, name: &str, value: f64) -> Result<(), RotorError> {
                match name {
                    $( $name => { self.$field = value; Ok(()) } )*
                    _ => Err(RotorError::UnknownParameter(name.to_string())),
                }
            }

            fn values(&self) -> [f64; PARAMETERS.len()] {
                [ $( self.$field, )* ]
            }
        }
    };
}

rotor_params! {
    /// Ω: running (spin) speed at t = 0 [rad/s]. The paper gives no running speed; the
    /// default 500 rad/s (4775 rpm) lies below the rigid-body modes. After t = 0 the spin is a
    /// state: it is only changed by the friction drag torque of the auxiliary-bearing contacts
    /// (no drive torque: the motor is assumed off / torque-free during the events studied).
    speed: "speed", "rad/s", 500.0, [0.0, 5000.0];
    /// c_i: radial clearance of auxiliary bearings A and B [m], eq. (2)-(4). Paper: collars allow
    /// 0.4 to 0.75 mm; default 0.5 mm.
    clearance: "clearance", "m", 0.5e-3, [0.4e-3, 0.75e-3];
    /// μ: dry (Coulomb) friction coefficient between rotor collar and auxiliary bearing [1].
    /// Not in the paper; 0.1 is typical of lubricated/dry steel on steel rubs.
    friction: "friction", "1", 0.1, [0.0, 1.0];
    /// t_f: time from which both AMBs stop acting (coil currents and bias off: no control
    /// force and no negative stiffness), i.e. a rotor drop [s]. Default: never (1e9 s).
    amb_failure_time: "amb.failureTime", "s", 1.0e9, [0.0, 1.0e12];
    /// a_s: base-motion (housing) acceleration along -y during the shock [m/s²]. In the housing
    /// frame, in which every position of this model is measured, the rotor then feels an
    /// inertial load m·a_s along +y (a positive value throws the rotor towards the top of the
    /// bearings; a negative value adds to gravity). Paper: up to 20 g.
    shock_acceleration: "shock.acceleration", "m/s2", 0.0, [-20.0 * G0, 20.0 * G0];
    /// Start time of the rectangular base-motion shock pulse [s].
    shock_start: "shock.start", "s", 0.0, [0.0, 1.0e12];
    /// Duration of the rectangular base-motion shock pulse [s] (0: no shock).
    shock_duration: "shock.duration", "s", 0.0, [0.0, 1.0e12];
    /// m·e: static unbalance at mid-span [kg m]; force m e Ω² rotating with the spin angle.
    /// Default 3.25e-5 kg m = balance grade G 2.5 for 6.5 kg at 500 rad/s (e = 5 µm).
    unbalance: "unbalance", "kg.m", 3.25e-5, [0.0, 1.0e-3];
    /// k_p: AMB proportional gain, per axis and bearing [N/m]. Paper: 5.1 MN/m.
    amb_kp: "amb.kp", "N/m", 5.1e6, [0.0, 1.0e8];
    /// k_i: AMB integral gain, per axis and bearing [N/(m s)]. Paper: "0.01 MNsm", read as
    /// 0.01 MN/(m s) = 1e4 N/(m s) (the only unit that makes it an integral gain).
    amb_ki: "amb.ki", "N/(m.s)", 1.0e4, [0.0, 1.0e10];
    /// k_d: AMB derivative gain, per axis and bearing [N s/m]. Paper: 0.01 MNs/m = 1e4 N s/m.
    amb_kd: "amb.kd", "N.s/m", 1.0e4, [0.0, 1.0e6];
    /// k_s: AMB negative (open-loop, bias-flux) stiffness per axis and bearing [N/m]. Paper:
    /// 3.9 MN/m at 0.8 mm AMB clearance. The net static stiffness is k_p - k_s.
    amb_negative_stiffness: "amb.negativeStiffness", "N/m", 3.9e6, [0.0, 1.0e8];
    /// F_max: force capacity of one AMB along each of its two control axes (at ±45° from the
    /// vertical) [N]. Paper: 2.6 kN. The commanded force per axis saturates at ±F_max.
    amb_force_capacity: "amb.forceCapacity", "N", 2600.0, [1.0, 1.0e6];
    /// ω_r: AMB force roll-off (first-order low-pass of the actuator/amplifier, applied to the
    /// PID command) [rad/s]. Paper: 275 Hz = 1727.9 rad/s.
    amb_rolloff: "amb.rolloff", "rad/s", 2.0 * core::f64::consts::PI * 275.0, [1.0, 1.0e7];
    /// AMB stator/core radial air gap [m]. Paper: 0.8 mm. Only checked: the auxiliary
    /// clearance must be smaller, so that the auxiliary bearings protect the AMBs.
    amb_clearance: "amb.clearance", "m", 0.8e-3, [1.0e-4, 5.0e-3];
    /// E: Young's modulus of collar and auxiliary bearing in eq. (3)-(4) [Pa] (steel). Bounds:
    /// metals, magnesium (45 GPa) to tungsten carbide (≈ 650 GPa).
    contact_youngs_modulus: "contact.youngsModulus", "Pa", 2.1e11, [4.0e10, 7.0e11];
    /// ν: Poisson's ratio of collar and auxiliary bearing in eq. (3) [1] (steel).
    contact_poisson_ratio: "contact.poissonRatio", "1", 0.3, [0.0, 0.499];
    /// L_i: axial length of the auxiliary-bearing contact, eq. (3)-(4) [m]. Not in the paper:
    /// 10 mm, the width of a thin-section rolling bearing of 40 mm bore.
    contact_length: "contact.length", "m", 10.0e-3, [1.0e-3, 0.1];
    /// R_i: outer radius of the rotor collar at A and B, eq. (3)-(4) [m]. Choice: 20 mm (40 mm
    /// collar on the 30 mm shaft). The bearing inner radius is r_i = R_i + c_i.
    contact_rotor_radius: "contact.rotorRadius", "m", 20.0e-3, [15.0e-3, 50.0e-3];
    /// v_ε: slip velocity of the regularised Coulomb law, μ f_n v/√(v²+v_ε²) [m/s].
    contact_friction_velocity: "contact.frictionVelocity", "m/s", 1.0e-2, [1.0e-6, 10.0];
    /// χ: Hunt-Crossley contact damping factor [s/m], f_n = f(δ)(1 + χ δ̇) with f(δ) from eq.
    /// (3)-(4). Not in the paper (eq. (3) is purely elastic); 5 s/m gives a coefficient of
    /// restitution ≈ 1 - 2χv/3 ≈ 0.67 for the 0.1 m/s impact of a 0.5 mm drop. 0: elastic.
    contact_damping: "contact.damping", "s/m", 5.0, [0.0, 1000.0];
    /// σ_y: yield strength of the softer of collar and auxiliary-bearing race [Pa], for the
    /// validity flag of the contact (`auxBearing*.elasticLimit`: the Hertz peak pressure over
    /// the 1.79 σ_y of the onset of yield). Not in the paper, which gives E and ν only; 1 GPa:
    /// a quenched-and-tempered alloy-steel collar (42CrMo4 / AISI 4140, 0.75 to 1.1 GPa); the
    /// race's hardened bearing steel (100Cr6 / 52100) yields near 2 GPa. Used by no force.
    contact_yield_strength: "contact.yieldStrength", "Pa", 1.0e9, [1.0e8, 5.0e9];
    /// E: Young's modulus of the shaft, eq. (1) [Pa] (steel). Bounds as for the contact: a much
    /// softer shaft would sag more than the clearance under its own weight.
    rotor_youngs_modulus: "rotor.youngsModulus", "Pa", 2.1e11, [4.0e10, 7.0e11];
    /// ν: Poisson's ratio of the shaft (shear modulus G = E/(2(1+ν)), Timoshenko) [1].
    rotor_poisson_ratio: "rotor.poissonRatio", "1", 0.3, [0.0, 0.499];
    /// ρ: density of shaft, collars and AMB cores [kg/m³] (steel).
    rotor_density: "rotor.density", "kg/m3", 7850.0, [1000.0, 20000.0];
    /// ζ: modal damping ratio of the flexible shaft modes (stationary damping C_r of eq. (1))
    /// [1]. Choice: 0.002, typical of a solid steel shaft with shrink-fitted parts.
    rotor_damping_ratio: "rotor.dampingRatio", "1", 0.002, [0.0, 0.5];
    /// g: gravity along -y [m/s²].
    gravity: "gravity", "m/s2", G0, [0.0, 100.0];
    /// Largest internal substep out of contact [s] (the linear part is integrated exactly, so
    /// this only bounds how late a contact onset is detected and the explicit AMB saturation).
    solver_max_step: "solver.maxStep", "s", 10.0e-6, [1.0e-7, 1.0e-4];
    /// Largest internal substep in contact [s] (implicit first-order-hold contact solve).
    /// 0 (the default): chosen per step, as long as the communication step (at most 10 µs)
    /// when both bearings predict that step (the interface-Jacobian coupling,
    /// docs/coupling.md), else 1 µs; a positive value overrides both.
    solver_contact_step: "solver.contactStep", "s", 0.0, [0.0, 1.0e-5];
}

impl RotorParams {
    /// Check every field against its bounds in [`PARAMETERS`] (finite, min ≤ v ≤ max): what
    /// the FMU checks of a restored state, whose parameters may be a set half-way through
    /// being changed.
    pub fn check_bounds(&self) -> Result<(), RotorError> {
        match aab_param_spec::first_refused(PARAMETERS, &self.values()) {
            Some((spec, value, reason)) => Err(RotorError::InvalidParameter {
                name: spec.name,
                value,
                reason,
            }),
            None => Ok(()),
        }
    }

    /// [`Self::check_bounds`] and the cross-conditions (auxiliary clearance smaller than the
    /// AMB clearance).
    pub fn validate(&self) -> Result<(), RotorError> {
        self.check_bounds()?;
        if self.clearance >= self.amb_clearance {
            return Err(RotorError::InvalidParameter {
                name: "clearance",
                value: self.clearance,
                reason: format!(
                    "auxiliary clearance must be smaller than the AMB clearance {:e} m",
                    self.amb_clearance
                ),
            });
        }
        Ok(())
    }
}
