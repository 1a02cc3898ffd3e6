//! Parameters of the active auxiliary bearing, one struct per physical component, and the
//! controller selection.
//!
//! Every real-valued parameter is declared once, in the `bearing_params!` invocation below:
//! its field path, FMU name, unit, default, physical bounds and description. From that one
//! row come [`PARAMETERS`] (what the FMU's variable table and `modelDescription.xml` show),
//! [`BearingParams::get`] / [`BearingParams::set`] by FMU name, the bounds check of
//! [`BearingParams::check_bounds`], the real-valued defaults of [`BearingParams::default`]
//! (Tables 1 and 2 of the paper plus the documented choices of `docs/physics.md`) and the
//! first lines of each field's documentation (`param_doc!`); a field's own doc comment adds
//! only what the row does not say (the source of a value, the reason for a choice). The
//! Boolean, integer and enumeration parameters have rows of their own kind in the same
//! invocation ([`BOOLEAN_PARAMETERS`], [`INTEGER_PARAMETERS`], [`ENUMERATION_PARAMETERS`]):
//! FMU name, default, bounds or items, and the one description the FMU shows.

use crate::error::BearingError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

pub use aab_param_spec::{BoolSpec, EnumItem, EnumSpec, IntSpec, ParamSpec};

macro_rules! bearing_params {
    (
        real {
            $( $first:ident $(. $rest:ident)* : $fmu:tt, $unit:literal, $default:expr,
                [$min:expr, $max:expr], $desc:literal; )*
        }
        boolean {
            $( $bfirst:ident $(. $brest:ident)* : $bfmu:tt, $bdefault:literal, $bdesc:literal; )*
        }
        integer {
            $( $ifirst:ident $(. $irest:ident)* : $ifmu:tt, $idefault:literal,
                [$imin:literal, $imax:literal], $idesc:literal; )*
        }
        enumeration {
            $( $efirst:ident $(. $erest:ident)* : $efmu:tt, $etype:literal, $eitems:expr,
                $edefault:expr, $edesc:literal; )*
        }
    ) => {
        /// Every real-valued parameter, in declaration order. The Boolean, integer and
        /// enumeration parameters are in [`BOOLEAN_PARAMETERS`], [`INTEGER_PARAMETERS`] and
        /// [`ENUMERATION_PARAMETERS`].
        pub const PARAMETERS: &[ParamSpec] = &[
            $( ParamSpec {
                name: $fmu,
                field: stringify!($first $(. $rest)*),
                unit: $unit,
                default: $default,
                description: $desc,
                min: $min,
                max: $max,
            }, )*
        ];

        /// Every Boolean parameter (a switch), in declaration order.
        pub const BOOLEAN_PARAMETERS: &[BoolSpec] = &[
            $( BoolSpec {
                name: $bfmu,
                field: stringify!($bfirst $(. $brest)*),
                default: $bdefault,
                description: $bdesc,
            }, )*
        ];

        /// Every integer parameter, in declaration order.
        pub const INTEGER_PARAMETERS: &[IntSpec] = &[
            $( IntSpec {
                name: $ifmu,
                field: stringify!($ifirst $(. $irest)*),
                default: $idefault,
                min: $imin,
                max: $imax,
                description: $idesc,
            }, )*
        ];

        /// Every enumeration parameter, in declaration order.
        pub const ENUMERATION_PARAMETERS: &[EnumSpec] = &[
            $( EnumSpec {
                name: $efmu,
                field: stringify!($efirst $(. $erest)*),
                type_name: $etype,
                items: $eitems,
                default: $edefault as i64,
                description: $edesc,
            }, )*
        ];

        /// The documentation of the field of FMU name `$fmu`, from its row: name, description,
        /// unit, bounds and default (a field of a type two components share shows both rows).
        macro_rules! param_doc {
            $( ($fmu) => {
                concat!(
                    "`", $fmu, "`: ", $desc, " [", $unit, "], within [", stringify!($min),
                    ", ", stringify!($max), "], default ", stringify!($default), "."
                )
            }; )*
            $( ($bfmu) => {
                concat!("`", $bfmu, "`: ", $bdesc, ". Default ", stringify!($bdefault), ".")
            }; )*
            $( ($ifmu) => {
                concat!(
                    "`", $ifmu, "`: ", $idesc, ", within [", stringify!($imin), ", ",
                    stringify!($imax), "], default ", stringify!($idefault), "."
                )
            }; )*
            $( ($efmu) => {
                concat!(
                    "`", $efmu, "`: ", $edesc, ". Default [`", stringify!($edefault), "`]."
                )
            }; )*
        }

        impl BearingParams {
            /// Value of the real-valued parameter of FMU name `name` (e.g. `"seal.stiffness"`,
            /// see [`PARAMETERS`]).
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( $fmu => Some(self.$first $(. $rest)*), )*
                    _ => None,
                }
            }

            /// Set the real-valued parameter of FMU name `name`; the value is checked by
            /// [`Self::validate`] later (cross-parameter checks need the whole set).
            pub fn set(&mut self, name: &str, value: f64) -> Result<(), BearingError> {
                match name {
                    $( $fmu => {
                        self.$first $(. $rest)* = value;
                        Ok(())
                    } )*
                    _ => Err(BearingError::UnknownParameter(name.to_string())),
                }
            }

            /// Every real-valued parameter, in the order of [`PARAMETERS`].
            fn values(&self) -> [f64; PARAMETERS.len()] {
                [ $( self.$first $(. $rest)*, )* ]
            }

            /// Every declared parameter at its declared default.
            fn set_declared_defaults(&mut self) {
                $( self.$first $(. $rest)* = $default; )*
                $( self.$bfirst $(. $brest)* = $bdefault; )*
                $( self.$ifirst $(. $irest)* = $idefault; )*
                $( self.$efirst $(. $erest)* = $edefault; )*
            }
        }
    };
}

bearing_params! {
    real {
    seal.stiffness: "seal.stiffness", "N/m", 1.0e6, [1.0, 1.0e10],
        "combined seal stiffness k_s, Table 2";
    seal.damping: "seal.damping", "N.s/m", 500.0, [0.0, 1.0e6],
        "combined seal damping c_s, Table 2";
    seal.preload: "seal.preload", "N", 5.0e3, [0.0, 1.0e6],
        "static plug/bearing contact force N_0 at rest (preload)";
    isolator.stiffness: "isolator.stiffness", "N/m", 1.0e6, [0.0, 1.0e10],
        "isolator stiffness k_i, Table 2";
    isolator.damping: "isolator.damping", "N.s/m", 100.0, [0.0, 1.0e6],
        "isolator damping c_i, Table 2";
    piezo.mass: "piezo.mass", "kg", 0.275, [1.0e-4, 100.0],
        "piezo stack mass m_a, Table 2";
    piezo.stiffness: "piezo.stiffness", "N/m", 100.0e6, [1.0e3, 1.0e11],
        "piezo stack stiffness k_a, Table 2";
    piezo.damping: "piezo.damping", "N.s/m", 324.0, [0.0, 1.0e6],
        "piezo stack damping c_a, Table 2";
    piezo.transform_ratio: "piezo.transformRatio", "N/V", 10.0, [1.0e-3, 1.0e4],
        "electromechanical transform ratio T, eq. (6)";
    piezo.max_voltage: "piezo.maxVoltage", "V", 1000.0, [1.0, 1.0e4],
        "maximum control voltage v_max, eq. (19)";
    piezo.hysteresis_width: "piezo.hysteresisWidth", "V", 75.0, [0.0, 1.0e4],
        "half-width r of the play hysteresis operator";
    plug.mass: "plug.mass", "kg", 0.025, [1.0e-5, 10.0],
        "plug mass m_p, Table 2";
    plug.contact_stiffness: "plug.contactStiffness", "N/m", 1.0e9, [1.0e5, 1.0e12],
        "plug/bearing contact stiffness k_c";
    bearing.mass: "bearing.mass", "kg", 0.18, [1.0e-3, 100.0],
        "auxiliary bearing mass m_b";
    line.actuator_chamber.length: "line.actuatorChamber.length", "m", 9.0e-3, [1.0e-4, 1.0],
        "actuator chamber length l(a), Table 1";
    line.actuator_chamber.diameter: "line.actuatorChamber.diameter", "m", 14.0e-3, [1.0e-4, 0.5],
        "actuator chamber diameter, Table 1";
    line.bearing_chamber.length: "line.bearingChamber.length", "m", 4.0e-3, [1.0e-4, 1.0],
        "bearing chamber length l(b), Table 1";
    line.bearing_chamber.diameter: "line.bearingChamber.diameter", "m", 14.0e-3, [1.0e-4, 0.5],
        "bearing chamber diameter, Table 1";
    line.internal.length: "line.internal.length", "m", 70.0e-3, [1.0e-4, 10.0],
        "internal pipe length l(i), Table 1";
    line.internal.inner_diameter: "line.internal.innerDiameter", "m", 3.0e-3, [1.0e-4, 0.1],
        "internal pipe inner diameter d_i, Table 1";
    line.internal.outer_diameter: "line.internal.outerDiameter", "m", 5.0e-3, [1.0e-4, 0.2],
        "internal pipe outer diameter d_o, Table 1";
    line.internal.poisson_ratio: "line.internal.poissonRatio", "1", 0.34, [0.0, 0.4999],
        "internal pipe Poisson's ratio µ, Table 1";
    line.internal.youngs_modulus: "line.internal.youngsModulus", "Pa", 104.0e9, [1.0e6, 1.0e12],
        "internal pipe Young's modulus E, Table 1";
    line.external.length: "line.external.length", "m", 350.0e-3, [1.0e-4, 10.0],
        "external pipe length l(e), Table 1";
    line.external.inner_diameter: "line.external.innerDiameter", "m", 3.36e-3, [1.0e-4, 0.1],
        "external pipe inner diameter d_i, Table 1";
    line.external.outer_diameter: "line.external.outerDiameter", "m", 4.8e-3, [1.0e-4, 0.2],
        "external pipe outer diameter d_o, Table 1";
    line.external.poisson_ratio: "line.external.poissonRatio", "1", 0.25, [0.0, 0.4999],
        "external pipe Poisson's ratio µ, Table 1";
    line.external.youngs_modulus: "line.external.youngsModulus", "Pa", 210.0e9, [1.0e6, 1.0e12],
        "external pipe Young's modulus E, Table 1";
    fluid.bulk_modulus: "fluid.bulkModulus", "Pa", 1.6e9, [1.0e6, 1.0e11],
        "fluid bulk modulus β, Table 1";
    fluid.viscosity: "fluid.viscosity", "Pa.s", 0.003, [0.0, 10.0],
        "fluid dynamic viscosity, Table 1";
    fluid.density: "fluid.density", "kg/m3", 860.0, [1.0, 2.0e4],
        "fluid density ρ, Table 1";
    pid.kp: "pid.kp", "N/m", 10.0e3, [0.0, 1.0e10],
        "proportional gain g_p, eq. (18)";
    pid.ki: "pid.ki", "N/(m.s)", 1.0e3, [0.0, 1.0e13],
        "integral gain g_i, eq. (18)";
    pid.kd: "pid.kd", "N.s/m", 900.0, [0.0, 1.0e7],
        "derivative gain g_d, eq. (18)";
    pid.cutoff: "pid.cutoff", "rad/s", 2.0 * PI * 1000.0, [1.0, 1.0e8],
        "derivative filter cut-off ω_c, eq. (18)";
    // control.retuned.*: chosen by crates/bearing-studies/examples/control_design.rs (docs/control.md, section 3).
    control.retuned.kp: "control.retuned.kp", "N/m", 2.0e6, [0.0, 1.0e10],
        "re-tuned PID proportional gain (docs/control.md)";
    control.retuned.ki: "control.retuned.ki", "N/(m.s)", 1.0e9, [0.0, 1.0e13],
        "re-tuned PID integral gain";
    control.retuned.kd: "control.retuned.kd", "N.s/m", 1.0e3, [0.0, 1.0e7],
        "re-tuned PID derivative gain";
    control.retuned.cutoff: "control.retuned.cutoff", "rad/s", 2.0 * PI * 1000.0, [1.0, 1.0e8],
        "re-tuned PID derivative filter cut-off";
    // control.admittance.*: designed on the loop closed through the contact (docs/control.md,
    // section 4): softening s G(0) = 0.14 (static stiffness −13 %, GM ≥ 6 dB on every ±30 %
    // plant), a small yield (y k_c ≤ 1e8 N/m at a 1e9 N/m contact: yield 0.3 is unstable
    // there) and damping, all rolled off at 150 Hz, far below the 579 Hz mode and the line's
    // wave modes; stable through a 1e7–1e9 N/m contact (tests/control.rs).
    control.admittance.softening: "control.admittance.softening", "N/m", 1.9e7, [0.0, 1.0e10],
        "admittance law: positive feedback of the bearing displacement (softening)";
    control.admittance.yield_gain: "control.admittance.yieldGain", "1", 0.1, [0.0, 100.0],
        "admittance law: feed-forward of the filtered contact force into u_c (yield)";
    control.admittance.damping: "control.admittance.damping", "N.s/m", 3.0e3, [0.0, 1.0e7],
        "admittance law: negative feedback of the bearing velocity";
    control.admittance.cutoff: "control.admittance.cutoff", "rad/s", 2.0 * PI * 150.0, [1.0, 1.0e8],
        "admittance law: low-pass cut-off of both paths";
    control.whirl.softening: "control.whirl.softening", "N/m", 1.9e7, [0.0, 1.0e10],
        "whirl-breaking law: positive feedback of the bearing displacement (softening)";
    control.whirl.yield_gain: "control.whirl.yieldGain", "1", 0.1, [0.0, 100.0],
        "whirl-breaking law: feed-forward of the filtered contact force into u_c";
    control.whirl.damping: "control.whirl.damping", "N.s/m", 6.0e3, [0.0, 1.0e7],
        "whirl-breaking law: negative feedback of the bearing velocity";
    control.whirl.cutoff: "control.whirl.cutoff", "rad/s", 2.0 * PI * 150.0, [1.0, 1.0e8],
        "whirl-breaking law: low-pass cut-off of both paths";
    end_stop.travel: "endStop.travel", "m", 200.0e-6, [1.0e-6, 0.1],
        "travel s_h of the bearing to its housing end stop, along each axis";
    end_stop.stiffness: "endStop.stiffness", "N/m", 1.0e9, [0.0, 1.0e12],
        "stiffness k_h of the bearing/housing end-stop contact (0: no end stop)";
    // Off by default: the default line.cavitation = true needs the full line (docs/physics.md,
    // "The line's modes above a cut-off").
    line.mode_cutoff: "line.modeCutoff", "Hz", 0.0, [0.0, 1.0e9],
        "cut-off above which the line's modes take their static value (0: the full line; \
         at least 1 kHz, and only with line.cavitation = false)";
    }
    boolean {
    control_on: "pid.enabled", false,
        "Control on: the law selected by the parameter controller acts, whichever it is, \
         not only the PID (the name is kept from when the PID was the only law); off holds \
         both voltages of each axis at v_max/2, the passive bearing";
    piezo.hysteresis: "piezo.hysteresis", false,
        "Rate-independent hysteresis v_c(q) of eq. (6) on (off by default)";
    line.cavitation: "line.cavitation", true,
        "Column separation at the vapour pressure (discrete vapour cavity model) on \
         (on by default; off: the linear fluid model, warned of below 0 Pa)";
    solver.modal_update: "solver.modalUpdate", true,
        "Each regime's update in its modal (block-diagonal) form where it has one (on by \
         default; off: the dense update in every regime, the same results to round-off)";
    }
    integer {
    line.segments: "line.segments", 4, [1, 64],
        "Lumped segments per pipe section of the time-domain line model (resolution)";
    }
    enumeration {
    controller: "controller", "ControllerType", CONTROLLER_ITEMS, Controller::PaperPid,
        "Which controller acts when pid.enabled is true (docs/control.md)";
    }
}

/// Combined seal (primary SKY seal + secondary O-ring) acting on each plug, Table 2.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SealParams {
    #[doc = param_doc!("seal.stiffness")]
    pub stiffness: f64,
    #[doc = param_doc!("seal.damping")]
    pub damping: f64,
    #[doc = param_doc!("seal.preload")]
    ///
    /// The bearing preload: it sets the static line pressure p_0 = N_0 / A_b. Our choice:
    /// 5 kN = T v_max / 2, so the stack is at its unstrained length at the bias voltage;
    /// docs/physics.md shows it keeps the paper's load cases free of lift-off and cavitation.
    pub preload: f64,
}

/// Rubber isolators supporting the hydraulic lines in the housing, Table 2.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IsolatorParams {
    #[doc = param_doc!("isolator.stiffness")]
    ///
    /// Acts laterally on the bearing end of each line, i.e. on the bearing along the
    /// *orthogonal* axis (layout, docs/physics.md).
    pub stiffness: f64,
    #[doc = param_doc!("isolator.damping")]
    pub damping: f64,
}

/// Housing end stop of the bearing's travel along each axis. Not in the paper (its Fig. 2,
/// the layout, is missing); a bearing that can be pushed without limit is not a machine
/// (docs/physics.md, section 1).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EndStopParams {
    #[doc = param_doc!("endStop.travel")]
    ///
    /// From the bearing's centred rest position. Our choice 200 µm: twice the 100 µm design
    /// stroke, so no load case within the design envelope reaches it.
    pub travel: f64,
    #[doc = param_doc!("endStop.stiffness")]
    ///
    /// Acts on |x_b| − s_h beyond the travel. Our choice 1 GN/m, the order of the plug
    /// contact k_c (steel on steel).
    pub stiffness: f64,
}

/// Piezo stack, eq. (5)-(6), Table 2.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PiezoParams {
    #[doc = param_doc!("piezo.mass")]
    pub mass: f64,
    #[doc = param_doc!("piezo.stiffness")]
    pub stiffness: f64,
    #[doc = param_doc!("piezo.damping")]
    pub damping: f64,
    #[doc = param_doc!("piezo.transformRatio")]
    ///
    /// Not in the paper; our choice 10 N/V: with v_max = 1000 V the stack's blocked force is
    /// T v_max = 10 kN (the load specification) and its free stroke T v_max / k_a = 100 µm
    /// (the displacement specification).
    pub transform_ratio: f64,
    #[doc = param_doc!("piezo.maxVoltage")]
    ///
    /// Not in the paper; our choice 1000 V (a high-voltage multilayer stack).
    pub max_voltage: f64,
    #[doc = param_doc!("piezo.hysteresis")]
    ///
    /// A play operator on the voltage. Off by default: the paper's results are linear and, in
    /// closed loop, "a near linear response from v_in to x_a can be achieved".
    pub hysteresis: bool,
    #[doc = param_doc!("piezo.hysteresisWidth")]
    ///
    /// The play (backlash) operator's. Our choice 75 V, i.e. a major-loop width of
    /// 2r / v_max = 15 %, typical of soft PZT driven open loop.
    pub hysteresis_width: f64,
}

/// Plug (piston) at the bearing end of each line, Table 2.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlugParams {
    #[doc = param_doc!("plug.mass")]
    pub mass: f64,
    #[doc = param_doc!("plug.contactStiffness")]
    ///
    /// Compression only, between plug and bearing outer race. Not in the paper; our choice
    /// 1 GN/m (steel on steel, kN loads); it is 150 times the hydraulic stiffness, so it
    /// changes the paper's quantities by < 1 %.
    pub contact_stiffness: f64,
}

/// The rolling-element auxiliary bearing.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BearingMassParams {
    #[doc = param_doc!("bearing.mass")]
    ///
    /// The paper's "System Configuration".
    pub mass: f64,
}

/// A piston chamber (treated as rigid walled; Table 1 gives no wall data).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ChamberParams {
    #[doc = param_doc!("line.actuatorChamber.length")]
    ///
    #[doc = param_doc!("line.bearingChamber.length")]
    pub length: f64,
    #[doc = param_doc!("line.actuatorChamber.diameter")]
    ///
    #[doc = param_doc!("line.bearingChamber.diameter")]
    ///
    /// The piston's diameter too.
    pub diameter: f64,
}

/// An elastic pipe of the hydraulic line, eq. (13), Table 1.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PipeParams {
    #[doc = param_doc!("line.internal.length")]
    ///
    #[doc = param_doc!("line.external.length")]
    pub length: f64,
    #[doc = param_doc!("line.internal.innerDiameter")]
    ///
    #[doc = param_doc!("line.external.innerDiameter")]
    pub inner_diameter: f64,
    #[doc = param_doc!("line.internal.outerDiameter")]
    ///
    #[doc = param_doc!("line.external.outerDiameter")]
    pub outer_diameter: f64,
    #[doc = param_doc!("line.internal.poissonRatio")]
    ///
    #[doc = param_doc!("line.external.poissonRatio")]
    ///
    /// Of the pipe wall.
    pub poisson_ratio: f64,
    #[doc = param_doc!("line.internal.youngsModulus")]
    ///
    #[doc = param_doc!("line.external.youngsModulus")]
    ///
    /// Of the pipe wall.
    pub youngs_modulus: f64,
}

/// The hydraulic line: four sections from the actuator to the bearing.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LineParams {
    /// Actuator piston chamber, Table 1 (9 mm long, 14 mm diameter).
    pub actuator_chamber: ChamberParams,
    /// Bearing piston chamber, Table 1 (4 mm long, 14 mm diameter).
    pub bearing_chamber: ChamberParams,
    /// Internal pipe, Table 1 (70 mm, 3/5 mm, copper-like E = 104 GPa).
    pub internal: PipeParams,
    /// External pipe, Table 1 (350 mm, 3.36/4.8 mm, steel E = 210 GPa).
    pub external: PipeParams,
    #[doc = param_doc!("line.segments")]
    ///
    /// The internal and external pipe each; the chambers get
    /// ceil(segments * l_chamber / l_internal) >= 1.
    pub segments: u32,
    #[doc = param_doc!("line.cavitation")]
    ///
    /// Where a node's absolute pressure would fall below the vapour pressure (0 Pa, to the
    /// model's accuracy): the discrete vapour cavity model (DVCM, Wylie & Streeter) at the
    /// lumped nodes, docs/physics.md §4.
    pub cavitation: bool,
    #[doc = param_doc!("line.modeCutoff")]
    ///
    /// The lumped line's modes (the line with its pistons held) above f_c are replaced by
    /// their static contribution ([`crate::line_reduction`]). At least [`MODE_CUTOFF_MIN`]
    /// where on (the specification's band stays exact), and not with `cavitation` (a node
    /// held at the vapour pressure is no combination of the kept modes).
    pub mode_cutoff: f64,
}

/// The hydraulic fluid (mineral oil), Table 1.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FluidParams {
    #[doc = param_doc!("fluid.bulkModulus")]
    pub bulk_modulus: f64,
    #[doc = param_doc!("fluid.viscosity")]
    ///
    /// µ_f: Table 1 writes "ν = 0.003 N s m^-2", a dynamic viscosity.
    pub viscosity: f64,
    #[doc = param_doc!("fluid.density")]
    pub density: f64,
}

/// Local PID position controller, eq. (18)-(19).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PidParams {
    #[doc = param_doc!("pid.kp")]
    pub kp: f64,
    #[doc = param_doc!("pid.ki")]
    ///
    /// The paper's "1 kN/ms", read as 1 kN/(m s).
    pub ki: f64,
    #[doc = param_doc!("pid.kd")]
    pub kd: f64,
    #[doc = param_doc!("pid.cutoff")]
    ///
    /// The paper's "1 kHz", read as 2π·1000 rad/s.
    pub cutoff: f64,
}

/// All parameters of one active auxiliary bearing (both axes share them).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BearingParams {
    /// Seals, Table 2.
    pub seal: SealParams,
    /// Isolators, Table 2.
    pub isolator: IsolatorParams,
    /// Piezo stacks, Table 2 and eq. (5)-(6).
    pub piezo: PiezoParams,
    /// Plugs, Table 2.
    pub plug: PlugParams,
    /// Rolling-element bearing.
    pub bearing: BearingMassParams,
    /// Housing end stop of the bearing's travel.
    #[serde(default = "default_end_stop")]
    pub end_stop: EndStopParams,
    /// Hydraulic line, Table 1.
    pub line: LineParams,
    /// Hydraulic fluid, Table 1.
    pub fluid: FluidParams,
    #[doc = param_doc!("pid.enabled")]
    ///
    /// Kept just before `pid`, where it was `pid.enabled`: the serialised FMU state (postcard,
    /// fields in order) is the same bytes.
    pub control_on: bool,
    /// The paper's PID controller, eq. (18)-(19).
    pub pid: PidParams,
    #[doc = param_doc!("controller")]
    #[serde(default)]
    pub controller: Controller,
    /// Gains of the controllers beyond the paper's PID (docs/control.md).
    #[serde(default = "default_control")]
    pub control: ControlParams,
    /// Numerical choices of the stepping engine.
    #[serde(default)]
    pub solver: SolverParams,
}

/// Numerical choices of the stepping engine: not physics (the results agree to round-off,
/// `tests/modal.rs`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    #[doc = param_doc!("solver.modalUpdate")]
    ///
    /// Off: the dense [Φ Γ] update in every mode (docs/physics.md, section 7).
    pub modal_update: bool,
}

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams { modal_update: true }
    }
}

/// Which controller acts when `control_on` (FMU `pid.enabled`) is true (off always means both
/// voltages at v_max/2, the passive bearing).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Controller {
    /// The paper's PID, eq. (18), with the gains `pid.kp`, `pid.ki`, `pid.kd`, `pid.cutoff`.
    #[default]
    PaperPid = 1,
    /// PID re-tuned on the identified plant, gains `control.retuned.*`.
    RetunedPid = 2,
    /// Contact-force reducing admittance law: the bearing yields under the contact force
    /// (softened, damped), within the voltage limits, and recentres.
    Admittance = 3,
    /// Whirl-breaking law: the admittance law plus strong damping of the bearing's motion, so
    /// a rub that drags the bearing round loses energy instead of locking into backward whirl.
    WhirlBreaking = 4,
}

/// The items of the FMU's `controller` enumeration (`ControllerType`): value, name and
/// description of each [`Controller`], in the order of [`Controller::ALL`].
pub const CONTROLLER_ITEMS: &[EnumItem] = &[
    (
        Controller::PaperPid as i64,
        "paperPid",
        "The paper's PID, eq. (18), gains pid.kp, pid.ki, pid.kd, pid.cutoff",
    ),
    (
        Controller::RetunedPid as i64,
        "retunedPid",
        "PID re-tuned on the identified plant (gain margin >= 6 dB, phase margin >= 45 deg on +-30 % plants), gains control.retuned.*",
    ),
    (
        Controller::Admittance as i64,
        "admittance",
        "Contact-force reducing law: the bearing yields under the contact force within the voltage limits and recentres, control.admittance.*",
    ),
    (
        Controller::WhirlBreaking as i64,
        "whirlBreaking",
        "Whirl-breaking law: contact-force yield plus active damping of the bearing motion, control.whirl.*",
    ),
];

impl Controller {
    /// All controllers in the order of their FMU enumeration values 1, 2, 3, 4.
    pub const ALL: [Controller; 4] = [
        Controller::PaperPid,
        Controller::RetunedPid,
        Controller::Admittance,
        Controller::WhirlBreaking,
    ];
    /// FMU enumeration value (1-based).
    pub fn value(self) -> i64 {
        self as i64
    }
    /// From an FMU enumeration value.
    pub fn from_value(v: i64) -> Option<Controller> {
        Controller::ALL.into_iter().find(|c| c.value() == v)
    }
    /// Its item of [`CONTROLLER_ITEMS`].
    fn item(self) -> &'static EnumItem {
        // ALL and CONTROLLER_ITEMS list the controllers in the same order (tested).
        &CONTROLLER_ITEMS[self as usize - 1]
    }
    /// FMU item name.
    pub fn name(self) -> &'static str {
        self.item().1
    }
    /// One-line description (the FMU enumeration item's).
    pub fn description(self) -> &'static str {
        self.item().2
    }
}

impl From<Controller> for i64 {
    fn from(c: Controller) -> i64 {
        c.value()
    }
}

impl TryFrom<i64> for Controller {
    type Error = i64;
    /// The controller of FMU enumeration value `v`, or `v` where it names none.
    fn try_from(v: i64) -> Result<Controller, i64> {
        Controller::from_value(v).ok_or(v)
    }
}

/// Gains of the re-tuned PID (same structure as eq. (18), negative feedback).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RetunedPidParams {
    #[doc = param_doc!("control.retuned.kp")]
    pub kp: f64,
    #[doc = param_doc!("control.retuned.ki")]
    pub ki: f64,
    #[doc = param_doc!("control.retuned.kd")]
    pub kd: f64,
    #[doc = param_doc!("control.retuned.cutoff")]
    pub cutoff: f64,
}

/// Parameters of a contact-force law (admittance and whirl breaking share the structure):
/// u_c = softening · LP(x_b) + LP(yield · f_c − damping · v_b), LP a first-order low-pass at
/// `cutoff` (the roll-off keeps the loop gain low at the line's wave modes near 1.5 and 3 kHz).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ForceLawParams {
    #[doc = param_doc!("control.admittance.softening")]
    ///
    #[doc = param_doc!("control.whirl.softening")]
    ///
    /// Lowers the bearing's static stiffness by the factor 1 − softening · G(0)
    /// (G(0) = 7.5 nm/N nominal).
    pub softening: f64,
    #[doc = param_doc!("control.admittance.yieldGain")]
    ///
    #[doc = param_doc!("control.whirl.yieldGain")]
    ///
    /// u_c = yield · f_c moves the bearing along the force.
    pub yield_gain: f64,
    #[doc = param_doc!("control.admittance.damping")]
    ///
    #[doc = param_doc!("control.whirl.damping")]
    pub damping: f64,
    #[doc = param_doc!("control.admittance.cutoff")]
    ///
    #[doc = param_doc!("control.whirl.cutoff")]
    pub cutoff: f64,
}

/// Parameters of the controllers beyond the paper's PID.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControlParams {
    /// Re-tuned PID.
    pub retuned: RetunedPidParams,
    /// Admittance (contact-force reducing) law.
    pub admittance: ForceLawParams,
    /// Whirl-breaking law.
    pub whirl: ForceLawParams,
}

/// Smallest `line.mode_cutoff` that is on [Hz]: the specification's 1 kHz band.
pub const MODE_CUTOFF_MIN: f64 = 1.0e3;

impl Default for BearingParams {
    fn default() -> Self {
        let mut p = BearingParams {
            seal: SealParams::default(),
            isolator: IsolatorParams::default(),
            piezo: PiezoParams::default(),
            plug: PlugParams::default(),
            bearing: BearingMassParams::default(),
            end_stop: EndStopParams::default(),
            line: LineParams::default(),
            fluid: FluidParams::default(),
            control_on: false,
            pid: PidParams::default(),
            controller: Controller::PaperPid,
            control: ControlParams::default(),
            solver: SolverParams::default(),
        };
        p.set_declared_defaults();
        p
    }
}

fn default_end_stop() -> EndStopParams {
    BearingParams::default().end_stop
}

fn default_control() -> ControlParams {
    BearingParams::default().control
}

/// Smallest allowed `line.segments` (its row's bound).
pub const SEGMENTS_MIN: u32 = INTEGER_PARAMETERS[0].min as u32;
/// Largest allowed `line.segments` (its row's bound: keeps the state small enough for fast
/// stepping).
pub const SEGMENTS_MAX: u32 = INTEGER_PARAMETERS[0].max as u32;

impl BearingParams {
    /// Check every real-valued parameter against its bounds in [`PARAMETERS`] (finite,
    /// min ≤ v ≤ max): what the FMU checks of a restored state, whose parameters may be a set
    /// half-way through being changed.
    pub fn check_bounds(&self) -> Result<(), BearingError> {
        match aab_param_spec::first_refused(PARAMETERS, &self.values()) {
            Some((spec, value, reason)) => Err(BearingError::InvalidParameter {
                name: spec.name,
                value,
                reason,
            }),
            None => Ok(()),
        }
    }

    /// [`Self::check_bounds`] and the cross-parameter conditions (pipe outer diameter > inner,
    /// hysteresis width < v_max/2, the line's mode cut-off, segments within
    /// [`SEGMENTS_MIN`], [`SEGMENTS_MAX`]). Errors name the FMU parameters.
    pub fn validate(&self) -> Result<(), BearingError> {
        self.check_bounds()?;
        for (pipe, name) in [
            (&self.line.internal, "line.internal.outerDiameter"),
            (&self.line.external, "line.external.outerDiameter"),
        ] {
            if pipe.outer_diameter <= pipe.inner_diameter {
                return Err(BearingError::InvalidParameter {
                    name,
                    value: pipe.outer_diameter,
                    reason: format!("must exceed the inner diameter {} m", pipe.inner_diameter),
                });
            }
        }
        if self.piezo.hysteresis_width >= 0.5 * self.piezo.max_voltage {
            return Err(BearingError::InvalidParameter {
                name: "piezo.hysteresisWidth",
                value: self.piezo.hysteresis_width,
                reason: "must be below v_max / 2".into(),
            });
        }
        let cutoff = self.line.mode_cutoff;
        if cutoff != 0.0 && cutoff < MODE_CUTOFF_MIN {
            return Err(BearingError::InvalidParameter {
                name: "line.modeCutoff",
                value: cutoff,
                reason: format!(
                    "must be 0 (the full line) or at least {MODE_CUTOFF_MIN} Hz (the \
                     specification's band is kept exact)"
                ),
            });
        }
        if cutoff != 0.0 && self.line.cavitation {
            return Err(BearingError::InvalidParameter {
                name: "line.modeCutoff",
                value: cutoff,
                reason: "needs line.cavitation = false: a node held at the vapour pressure is \
                         no combination of the kept line modes (set line.modeCutoff = 0 for \
                         the cavity model)"
                    .into(),
            });
        }
        if !(SEGMENTS_MIN..=SEGMENTS_MAX).contains(&self.line.segments) {
            return Err(BearingError::InvalidParameter {
                name: "line.segments",
                value: self.line.segments as f64,
                reason: format!("must be in [{SEGMENTS_MIN}, {SEGMENTS_MAX}]"),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_valid_and_named_access_round_trips() {
        let p = BearingParams::default();
        p.validate().unwrap();
        for (spec, v) in PARAMETERS.iter().zip(p.values()) {
            assert_eq!(p.get(spec.name), Some(v), "{}", spec.name);
            assert!(
                v >= spec.min && v <= spec.max,
                "{} default {v} out of bounds",
                spec.name
            );
            let mut q = p.clone();
            q.set(spec.name, v * 0.5 + spec.min * 0.5).unwrap();
            assert_eq!(q.get(spec.name).unwrap(), v * 0.5 + spec.min * 0.5);
        }
        assert!(p.clone().set("no.such", 1.0).is_err());
        // By FMU name only: the Rust path of a renamed field is no name.
        assert_eq!(p.get("piezo.transform_ratio"), None);
        assert!(p.clone().set("piezo.transform_ratio", 1.0).is_err());
    }

    /// The FMU name is the field path with each `_x` written `X`, unique; the declared default
    /// is the default's value.
    #[test]
    fn every_declaration_is_consistent() {
        let p = BearingParams::default();
        let mut seen = std::collections::BTreeSet::new();
        for spec in PARAMETERS {
            let mut camel = String::new();
            let mut up = false;
            for c in spec.field.chars() {
                match (c, up) {
                    ('_', _) => up = true,
                    (c, true) => {
                        camel.extend(c.to_uppercase());
                        up = false;
                    }
                    (c, false) => camel.push(c),
                }
            }
            assert_eq!(spec.name, camel, "{}", spec.field);
            assert!(seen.insert(spec.name), "{} twice", spec.name);
            assert_eq!(p.get(spec.name), Some(spec.default), "{}", spec.name);
        }
    }

    /// The rows of the other kinds: `line.segments` is the only integer (the bounds
    /// `SEGMENTS_MIN`, `SEGMENTS_MAX` are read from it) and every declared default is the
    /// default's value.
    #[test]
    fn the_other_kinds_declare_the_defaults() {
        let p = BearingParams::default();
        let switches = [
            p.control_on,
            p.piezo.hysteresis,
            p.line.cavitation,
            p.solver.modal_update,
        ];
        assert_eq!(BOOLEAN_PARAMETERS.len(), switches.len());
        for (spec, v) in BOOLEAN_PARAMETERS.iter().zip(switches) {
            assert_eq!(spec.default, v, "{}", spec.name);
        }
        assert_eq!(
            (BOOLEAN_PARAMETERS[0].name, BOOLEAN_PARAMETERS[0].field),
            ("pid.enabled", "control_on")
        );
        let [segments] = INTEGER_PARAMETERS else {
            panic!("one integer parameter")
        };
        assert_eq!(segments.field, "line.segments");
        assert_eq!(i64::from(segments.default), i64::from(p.line.segments));
        assert!(segments.admits(segments.default.into()));
        let [controller] = ENUMERATION_PARAMETERS else {
            panic!("one enumeration parameter")
        };
        assert_eq!(controller.default, p.controller.value());
        assert_eq!(controller.items, CONTROLLER_ITEMS);
    }

    /// A bound is refused under the FMU name, before any cross-condition.
    #[test]
    fn check_bounds_names_the_fmu_parameter() {
        let mut p = BearingParams::default();
        p.piezo.transform_ratio = -1.0;
        assert!(matches!(
            p.check_bounds(),
            Err(BearingError::InvalidParameter {
                name: "piezo.transformRatio",
                ..
            })
        ));
        p.piezo.transform_ratio = f64::INFINITY;
        let e = p.validate().unwrap_err().to_string();
        assert!(
            e.contains("piezo.transformRatio") && e.contains("finite"),
            "{e}"
        );
    }

    /// `control_on` was `pid.enabled`, the first field of `PidParams`; kept just before `pid`
    /// it serialises (postcard: the fields in order, no names) to the same bytes, so FMU states
    /// saved before the rename still restore. The old layout is mirrored here.
    #[test]
    fn control_on_serialises_where_pid_enabled_was() {
        #[derive(Serialize)]
        struct OldPid {
            enabled: bool,
            kp: f64,
            ki: f64,
            kd: f64,
            cutoff: f64,
        }
        #[derive(Serialize)]
        struct Old<'a> {
            seal: &'a SealParams,
            isolator: &'a IsolatorParams,
            piezo: &'a PiezoParams,
            plug: &'a PlugParams,
            bearing: &'a BearingMassParams,
            end_stop: &'a EndStopParams,
            line: &'a LineParams,
            fluid: &'a FluidParams,
            pid: OldPid,
            controller: Controller,
            control: &'a ControlParams,
            solver: &'a SolverParams,
        }
        let p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        let old = Old {
            seal: &p.seal,
            isolator: &p.isolator,
            piezo: &p.piezo,
            plug: &p.plug,
            bearing: &p.bearing,
            end_stop: &p.end_stop,
            line: &p.line,
            fluid: &p.fluid,
            pid: OldPid {
                enabled: p.control_on,
                kp: p.pid.kp,
                ki: p.pid.ki,
                kd: p.pid.kd,
                cutoff: p.pid.cutoff,
            },
            controller: p.controller,
            control: &p.control,
            solver: &p.solver,
        };
        assert_eq!(
            postcard::to_allocvec(&p).unwrap(),
            postcard::to_allocvec(&old).unwrap()
        );
    }

    #[test]
    fn enumeration_values_round_trip() {
        for (c, item) in Controller::ALL.into_iter().zip(CONTROLLER_ITEMS) {
            assert_eq!(Controller::from_value(c.value()), Some(c));
            assert_eq!(c.value(), item.0);
            assert_eq!((c.name(), c.description()), (item.1, item.2));
        }
        assert_eq!(CONTROLLER_ITEMS.len(), Controller::ALL.len());
        assert_eq!(Controller::from_value(0), None);
        assert_eq!(Controller::from_value(5), None);
    }

    #[test]
    fn validate_rejects_bad_values() {
        let mut p = BearingParams::default();
        p.line.external.outer_diameter = 3.0e-3;
        assert!(matches!(
            p.validate(),
            Err(BearingError::InvalidParameter {
                name: "line.external.outerDiameter",
                ..
            })
        ));
        let mut p = BearingParams::default();
        p.plug.mass = f64::NAN;
        assert!(p.validate().is_err());
        let mut p = BearingParams::default();
        p.seal.stiffness = -1.0;
        assert!(p.validate().is_err());
        let mut p = BearingParams::default();
        p.line.segments = 0;
        assert!(p.validate().is_err());
        let mut p = BearingParams::default();
        p.piezo.hysteresis_width = 600.0;
        assert!(p.validate().is_err());
    }
}
