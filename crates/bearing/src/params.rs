//! Parameters of the active auxiliary bearing, one struct per physical component.
//!
//! Field names map 1:1 onto the FMU's structured parameter names (`seal.stiffness`,
//! `line.external.length`, ...). Defaults are the paper's Tables 1 and 2 plus the documented
//! choices of `docs/physics.md` (T, v_max, preload, contact stiffness, PID units).
//! [`PARAMETERS`] lists every real-valued parameter with unit, description and physical bounds
//! that the FMU copies into `min`/`max`; [`BearingParams::get`] / [`BearingParams::set`] access
//! them by name.

use crate::control::{ControlParams, Controller};
use crate::error::BearingError;
use serde::{Deserialize, Serialize};

/// Combined seal (primary SKY seal + secondary O-ring) acting on each plug, Table 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SealParams {
    /// Combined seal stiffness k_s [N/m], Table 2 (1 MN/m).
    pub stiffness: f64,
    /// Combined seal damping c_s [N s/m], Table 2 (500 N s/m).
    pub damping: f64,
    /// Static compressive contact force N_0 between each plug and the bearing at rest [N]
    /// (the bearing preload; it sets the static line pressure p_0 = N_0 / A_b). Our choice:
    /// 5 kN = T v_max / 2, so the stack is at its unstrained length at the bias voltage;
    /// docs/physics.md shows it keeps the paper's load cases free of lift-off and cavitation.
    pub preload: f64,
}

/// Rubber isolators supporting the hydraulic lines in the housing, Table 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IsolatorParams {
    /// Isolator stiffness k_i [N/m], Table 2 (1 MN/m). Acts laterally on the bearing end of
    /// each line, i.e. on the bearing along the *orthogonal* axis (layout, docs/physics.md).
    pub stiffness: f64,
    /// Isolator damping c_i [N s/m], Table 2 (100 N s/m).
    pub damping: f64,
}

/// Housing end stop of the bearing's travel along each axis. Not in the paper (its Fig. 2,
/// the layout, is missing); a bearing that can be pushed without limit is not a machine
/// (docs/physics.md, section 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EndStopParams {
    /// Travel s_h of the bearing from its centred rest position to the housing along each
    /// axis [m]. Our choice 200 µm: twice the 100 µm design stroke, so no load case within
    /// the design envelope reaches it.
    pub travel: f64,
    /// Stiffness k_h of the bearing/housing contact [N/m], acting on |x_b| − s_h beyond the
    /// travel. Our choice 1 GN/m, the order of the plug contact k_c (steel on steel).
    pub stiffness: f64,
}

impl Default for EndStopParams {
    fn default() -> Self {
        EndStopParams {
            travel: 200.0e-6,
            stiffness: 1.0e9,
        }
    }
}

/// Piezo stack, eq. (5)-(6), Table 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PiezoParams {
    /// Stack mass m_a [kg], Table 2 (275 g).
    pub mass: f64,
    /// Stack stiffness k_a [N/m], Table 2 (100 MN/m).
    pub stiffness: f64,
    /// Stack damping c_a [N s/m], Table 2 (324 N s/m).
    pub damping: f64,
    /// Electromechanical transform ratio T [N/V], eq. (6). Not in the paper; our choice
    /// 10 N/V: with v_max = 1000 V the stack's blocked force is T v_max = 10 kN (the load
    /// specification) and its free stroke T v_max / k_a = 100 µm (the displacement specification).
    pub transform_ratio: f64,
    /// Maximum control voltage v_max [V], eq. (19). Not in the paper; our choice 1000 V
    /// (a high-voltage multilayer stack).
    pub max_voltage: f64,
    /// Enable the rate-independent hysteresis operator v_c(q) of eq. (6) (a play operator on
    /// the voltage). Off by default: the paper's results are linear and, in closed loop,
    /// "a near linear response from v_in to x_a can be achieved".
    pub hysteresis: bool,
    /// Half-width r of the play (backlash) hysteresis operator [V]; our choice 75 V, i.e. a
    /// major-loop width of 2r / v_max = 15 %, typical of soft PZT driven open loop.
    pub hysteresis_width: f64,
}

/// Plug (piston) at the bearing end of each line, Table 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlugParams {
    /// Plug mass m_p [kg], Table 2 (25 g).
    pub mass: f64,
    /// Compression-only contact stiffness k_c between plug and bearing outer race [N/m].
    /// Not in the paper; our choice 1 GN/m (steel on steel, kN loads); it is 150 times the
    /// hydraulic stiffness, so it changes the paper's quantities by < 1 %.
    pub contact_stiffness: f64,
}

/// The rolling-element auxiliary bearing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BearingMassParams {
    /// Bearing mass m_b [kg], "System Configuration" (0.18 kg).
    pub mass: f64,
}

/// A piston chamber (treated as rigid walled; Table 1 gives no wall data).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChamberParams {
    /// Chamber length l [m], Table 1.
    pub length: f64,
    /// Chamber (= piston) diameter [m], Table 1 (14 mm).
    pub diameter: f64,
}

/// An elastic pipe of the hydraulic line, eq. (13), Table 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PipeParams {
    /// Pipe length l [m], Table 1.
    pub length: f64,
    /// Inner diameter d_i [m], Table 1.
    pub inner_diameter: f64,
    /// Outer diameter d_o [m], Table 1.
    pub outer_diameter: f64,
    /// Poisson's ratio µ of the pipe wall [-], Table 1.
    pub poisson_ratio: f64,
    /// Young's modulus E of the pipe wall [Pa], Table 1.
    pub youngs_modulus: f64,
}

/// The hydraulic line: four sections from the actuator to the bearing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineParams {
    /// Actuator piston chamber, Table 1 (9 mm long, 14 mm diameter).
    pub actuator_chamber: ChamberParams,
    /// Bearing piston chamber, Table 1 (4 mm long, 14 mm diameter).
    pub bearing_chamber: ChamberParams,
    /// Internal pipe, Table 1 (70 mm, 3/5 mm, copper-like E = 104 GPa).
    pub internal: PipeParams,
    /// External pipe, Table 1 (350 mm, 3.36/4.8 mm, steel E = 210 GPa).
    pub external: PipeParams,
    /// Lumped segments per pipe section (internal and external pipe each); the chambers get
    /// ceil(segments * l_chamber / l_internal) >= 1. Resolution of the time-domain line.
    pub segments: u32,
    /// Column separation where a node's absolute pressure would fall below the vapour pressure
    /// (0 Pa, to the model's accuracy): the discrete vapour cavity model (DVCM, Wylie &
    /// Streeter) at the lumped nodes, docs/physics.md §4. Our default: on.
    pub cavitation: bool,
}

/// The hydraulic fluid (mineral oil), Table 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FluidParams {
    /// Fluid bulk modulus β [Pa], Table 1 (1.6 GPa).
    pub bulk_modulus: f64,
    /// Dynamic viscosity µ_f [Pa s], Table 1 ("ν = 0.003 N s m^-2", a dynamic viscosity).
    pub viscosity: f64,
    /// Fluid density ρ [kg/m^3], Table 1 (860).
    pub density: f64,
}

/// Local PID position controller, eq. (18)-(19).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PidParams {
    /// Controller on; off holds both voltages of each axis at v_max / 2.
    pub enabled: bool,
    /// Proportional gain g_p [N/m], paper 10 kN/m.
    pub kp: f64,
    /// Integral gain g_i [N/(m s)], paper "1 kN/ms" read as 1 kN/(m s).
    pub ki: f64,
    /// Derivative gain g_d [N s/m], paper 0.9 kN s/m.
    pub kd: f64,
    /// Derivative filter cut-off ω_c [rad/s], paper "1 kHz" read as 2π·1000 rad/s.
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
    #[serde(default)]
    pub end_stop: EndStopParams,
    /// Hydraulic line, Table 1.
    pub line: LineParams,
    /// Hydraulic fluid, Table 1.
    pub fluid: FluidParams,
    /// PID controller, eq. (18)-(19); `pid.enabled` switches whichever controller is selected.
    pub pid: PidParams,
    /// Which controller acts when `pid.enabled` (docs/control.md); default the paper's PID.
    #[serde(default)]
    pub controller: Controller,
    /// Gains of the controllers beyond the paper's PID (docs/control.md).
    #[serde(default)]
    pub control: ControlParams,
}

impl Default for BearingParams {
    fn default() -> Self {
        BearingParams {
            seal: SealParams {
                stiffness: 1.0e6,
                damping: 500.0,
                preload: 5.0e3,
            },
            isolator: IsolatorParams {
                stiffness: 1.0e6,
                damping: 100.0,
            },
            piezo: PiezoParams {
                mass: 0.275,
                stiffness: 100.0e6,
                damping: 324.0,
                transform_ratio: 10.0,
                max_voltage: 1000.0,
                hysteresis: false,
                hysteresis_width: 75.0,
            },
            plug: PlugParams {
                mass: 0.025,
                contact_stiffness: 1.0e9,
            },
            bearing: BearingMassParams { mass: 0.18 },
            end_stop: EndStopParams::default(),
            line: LineParams {
                actuator_chamber: ChamberParams {
                    length: 9.0e-3,
                    diameter: 14.0e-3,
                },
                bearing_chamber: ChamberParams {
                    length: 4.0e-3,
                    diameter: 14.0e-3,
                },
                internal: PipeParams {
                    length: 70.0e-3,
                    inner_diameter: 3.0e-3,
                    outer_diameter: 5.0e-3,
                    poisson_ratio: 0.34,
                    youngs_modulus: 104.0e9,
                },
                external: PipeParams {
                    length: 350.0e-3,
                    inner_diameter: 3.36e-3,
                    outer_diameter: 4.8e-3,
                    poisson_ratio: 0.25,
                    youngs_modulus: 210.0e9,
                },
                segments: 4,
                cavitation: true,
            },
            fluid: FluidParams {
                bulk_modulus: 1.6e9,
                viscosity: 0.003,
                density: 860.0,
            },
            pid: PidParams {
                enabled: false,
                kp: 10.0e3,
                ki: 1.0e3,
                kd: 900.0,
                cutoff: 2.0 * std::f64::consts::PI * 1000.0,
            },
            controller: Controller::PaperPid,
            control: ControlParams::default(),
        }
    }
}

/// Description and physical bounds of one real-valued parameter (inclusive bounds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// Structured FMU name, e.g. `seal.stiffness`.
    pub name: &'static str,
    /// SI unit string.
    pub unit: &'static str,
    /// Symbol and source.
    pub description: &'static str,
    /// Smallest physically meaningful value.
    pub min: f64,
    /// Largest physically meaningful value.
    pub max: f64,
}

const fn p(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    min: f64,
    max: f64,
) -> ParamInfo {
    ParamInfo {
        name,
        unit,
        description,
        min,
        max,
    }
}

/// Every real-valued parameter with unit, description and bounds. Booleans `pid.enabled`,
/// `piezo.hysteresis`, `line.cavitation` and the integer `line.segments` (bounds [`SEGMENTS_MIN`], [`SEGMENTS_MAX`])
/// are separate fields.
pub const PARAMETERS: &[ParamInfo] = &[
    p(
        "seal.stiffness",
        "N/m",
        "combined seal stiffness k_s, Table 2",
        1.0,
        1.0e10,
    ),
    p(
        "seal.damping",
        "N.s/m",
        "combined seal damping c_s, Table 2",
        0.0,
        1.0e6,
    ),
    p(
        "seal.preload",
        "N",
        "static plug/bearing contact force N_0 at rest (preload)",
        0.0,
        1.0e6,
    ),
    p(
        "isolator.stiffness",
        "N/m",
        "isolator stiffness k_i, Table 2",
        0.0,
        1.0e10,
    ),
    p(
        "isolator.damping",
        "N.s/m",
        "isolator damping c_i, Table 2",
        0.0,
        1.0e6,
    ),
    p(
        "piezo.mass",
        "kg",
        "piezo stack mass m_a, Table 2",
        1.0e-4,
        100.0,
    ),
    p(
        "piezo.stiffness",
        "N/m",
        "piezo stack stiffness k_a, Table 2",
        1.0e3,
        1.0e11,
    ),
    p(
        "piezo.damping",
        "N.s/m",
        "piezo stack damping c_a, Table 2",
        0.0,
        1.0e6,
    ),
    p(
        "piezo.transform_ratio",
        "N/V",
        "electromechanical transform ratio T, eq. (6)",
        1.0e-3,
        1.0e4,
    ),
    p(
        "piezo.max_voltage",
        "V",
        "maximum control voltage v_max, eq. (19)",
        1.0,
        1.0e4,
    ),
    p(
        "piezo.hysteresis_width",
        "V",
        "half-width r of the play hysteresis operator",
        0.0,
        1.0e4,
    ),
    p("plug.mass", "kg", "plug mass m_p, Table 2", 1.0e-5, 10.0),
    p(
        "plug.contact_stiffness",
        "N/m",
        "plug/bearing contact stiffness k_c",
        1.0e5,
        1.0e12,
    ),
    p(
        "bearing.mass",
        "kg",
        "auxiliary bearing mass m_b",
        1.0e-3,
        100.0,
    ),
    p(
        "line.actuator_chamber.length",
        "m",
        "actuator chamber length l(a), Table 1",
        1.0e-4,
        1.0,
    ),
    p(
        "line.actuator_chamber.diameter",
        "m",
        "actuator chamber diameter, Table 1",
        1.0e-4,
        0.5,
    ),
    p(
        "line.bearing_chamber.length",
        "m",
        "bearing chamber length l(b), Table 1",
        1.0e-4,
        1.0,
    ),
    p(
        "line.bearing_chamber.diameter",
        "m",
        "bearing chamber diameter, Table 1",
        1.0e-4,
        0.5,
    ),
    p(
        "line.internal.length",
        "m",
        "internal pipe length l(i), Table 1",
        1.0e-4,
        10.0,
    ),
    p(
        "line.internal.inner_diameter",
        "m",
        "internal pipe inner diameter d_i, Table 1",
        1.0e-4,
        0.1,
    ),
    p(
        "line.internal.outer_diameter",
        "m",
        "internal pipe outer diameter d_o, Table 1",
        1.0e-4,
        0.2,
    ),
    p(
        "line.internal.poisson_ratio",
        "1",
        "internal pipe Poisson's ratio µ, Table 1",
        0.0,
        0.4999,
    ),
    p(
        "line.internal.youngs_modulus",
        "Pa",
        "internal pipe Young's modulus E, Table 1",
        1.0e6,
        1.0e12,
    ),
    p(
        "line.external.length",
        "m",
        "external pipe length l(e), Table 1",
        1.0e-4,
        10.0,
    ),
    p(
        "line.external.inner_diameter",
        "m",
        "external pipe inner diameter d_i, Table 1",
        1.0e-4,
        0.1,
    ),
    p(
        "line.external.outer_diameter",
        "m",
        "external pipe outer diameter d_o, Table 1",
        1.0e-4,
        0.2,
    ),
    p(
        "line.external.poisson_ratio",
        "1",
        "external pipe Poisson's ratio µ, Table 1",
        0.0,
        0.4999,
    ),
    p(
        "line.external.youngs_modulus",
        "Pa",
        "external pipe Young's modulus E, Table 1",
        1.0e6,
        1.0e12,
    ),
    p(
        "fluid.bulk_modulus",
        "Pa",
        "fluid bulk modulus β, Table 1",
        1.0e6,
        1.0e11,
    ),
    p(
        "fluid.viscosity",
        "Pa.s",
        "fluid dynamic viscosity, Table 1",
        0.0,
        10.0,
    ),
    p(
        "fluid.density",
        "kg/m3",
        "fluid density ρ, Table 1",
        1.0,
        2.0e4,
    ),
    p(
        "pid.kp",
        "N/m",
        "proportional gain g_p, eq. (18)",
        0.0,
        1.0e10,
    ),
    p(
        "pid.ki",
        "N/(m.s)",
        "integral gain g_i, eq. (18)",
        0.0,
        1.0e13,
    ),
    p(
        "pid.kd",
        "N.s/m",
        "derivative gain g_d, eq. (18)",
        0.0,
        1.0e7,
    ),
    p(
        "pid.cutoff",
        "rad/s",
        "derivative filter cut-off ω_c, eq. (18)",
        1.0,
        1.0e8,
    ),
    p(
        "control.retuned.kp",
        "N/m",
        "re-tuned PID proportional gain (docs/control.md)",
        0.0,
        1.0e10,
    ),
    p(
        "control.retuned.ki",
        "N/(m.s)",
        "re-tuned PID integral gain",
        0.0,
        1.0e13,
    ),
    p(
        "control.retuned.kd",
        "N.s/m",
        "re-tuned PID derivative gain",
        0.0,
        1.0e7,
    ),
    p(
        "control.retuned.cutoff",
        "rad/s",
        "re-tuned PID derivative filter cut-off",
        1.0,
        1.0e8,
    ),
    p(
        "control.admittance.softening",
        "N/m",
        "admittance law: positive feedback of the bearing displacement (softening)",
        0.0,
        1.0e10,
    ),
    p(
        "control.admittance.yield_gain",
        "1",
        "admittance law: feed-forward of the filtered contact force into u_c (yield)",
        0.0,
        100.0,
    ),
    p(
        "control.admittance.damping",
        "N.s/m",
        "admittance law: negative feedback of the bearing velocity",
        0.0,
        1.0e7,
    ),
    p(
        "control.admittance.cutoff",
        "rad/s",
        "admittance law: low-pass cut-off of both paths",
        1.0,
        1.0e8,
    ),
    p(
        "control.whirl.softening",
        "N/m",
        "whirl-breaking law: positive feedback of the bearing displacement (softening)",
        0.0,
        1.0e10,
    ),
    p(
        "control.whirl.yield_gain",
        "1",
        "whirl-breaking law: feed-forward of the filtered contact force into u_c",
        0.0,
        100.0,
    ),
    p(
        "control.whirl.damping",
        "N.s/m",
        "whirl-breaking law: negative feedback of the bearing velocity",
        0.0,
        1.0e7,
    ),
    p(
        "control.whirl.cutoff",
        "rad/s",
        "whirl-breaking law: low-pass cut-off of both paths",
        1.0,
        1.0e8,
    ),
    p(
        "end_stop.travel",
        "m",
        "travel s_h of the bearing to its housing end stop, along each axis",
        1.0e-6,
        0.1,
    ),
    p(
        "end_stop.stiffness",
        "N/m",
        "stiffness k_h of the bearing/housing end-stop contact (0: no end stop)",
        0.0,
        1.0e12,
    ),
];

/// Smallest allowed `line.segments`.
pub const SEGMENTS_MIN: u32 = 1;
/// Largest allowed `line.segments` (keeps the state small enough for fast stepping).
pub const SEGMENTS_MAX: u32 = 64;

impl BearingParams {
    fn slot(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "seal.stiffness" => &mut self.seal.stiffness,
            "seal.damping" => &mut self.seal.damping,
            "seal.preload" => &mut self.seal.preload,
            "isolator.stiffness" => &mut self.isolator.stiffness,
            "isolator.damping" => &mut self.isolator.damping,
            "piezo.mass" => &mut self.piezo.mass,
            "piezo.stiffness" => &mut self.piezo.stiffness,
            "piezo.damping" => &mut self.piezo.damping,
            "piezo.transform_ratio" => &mut self.piezo.transform_ratio,
            "piezo.max_voltage" => &mut self.piezo.max_voltage,
            "piezo.hysteresis_width" => &mut self.piezo.hysteresis_width,
            "plug.mass" => &mut self.plug.mass,
            "plug.contact_stiffness" => &mut self.plug.contact_stiffness,
            "bearing.mass" => &mut self.bearing.mass,
            "line.actuator_chamber.length" => &mut self.line.actuator_chamber.length,
            "line.actuator_chamber.diameter" => &mut self.line.actuator_chamber.diameter,
            "line.bearing_chamber.length" => &mut self.line.bearing_chamber.length,
            "line.bearing_chamber.diameter" => &mut self.line.bearing_chamber.diameter,
            "line.internal.length" => &mut self.line.internal.length,
            "line.internal.inner_diameter" => &mut self.line.internal.inner_diameter,
            "line.internal.outer_diameter" => &mut self.line.internal.outer_diameter,
            "line.internal.poisson_ratio" => &mut self.line.internal.poisson_ratio,
            "line.internal.youngs_modulus" => &mut self.line.internal.youngs_modulus,
            "line.external.length" => &mut self.line.external.length,
            "line.external.inner_diameter" => &mut self.line.external.inner_diameter,
            "line.external.outer_diameter" => &mut self.line.external.outer_diameter,
            "line.external.poisson_ratio" => &mut self.line.external.poisson_ratio,
            "line.external.youngs_modulus" => &mut self.line.external.youngs_modulus,
            "fluid.bulk_modulus" => &mut self.fluid.bulk_modulus,
            "fluid.viscosity" => &mut self.fluid.viscosity,
            "fluid.density" => &mut self.fluid.density,
            "pid.kp" => &mut self.pid.kp,
            "pid.ki" => &mut self.pid.ki,
            "pid.kd" => &mut self.pid.kd,
            "pid.cutoff" => &mut self.pid.cutoff,
            "control.retuned.kp" => &mut self.control.retuned.kp,
            "control.retuned.ki" => &mut self.control.retuned.ki,
            "control.retuned.kd" => &mut self.control.retuned.kd,
            "control.retuned.cutoff" => &mut self.control.retuned.cutoff,
            "control.admittance.softening" => &mut self.control.admittance.softening,
            "control.admittance.yield_gain" => &mut self.control.admittance.yield_gain,
            "control.admittance.damping" => &mut self.control.admittance.damping,
            "control.admittance.cutoff" => &mut self.control.admittance.cutoff,
            "control.whirl.softening" => &mut self.control.whirl.softening,
            "control.whirl.yield_gain" => &mut self.control.whirl.yield_gain,
            "control.whirl.damping" => &mut self.control.whirl.damping,
            "control.whirl.cutoff" => &mut self.control.whirl.cutoff,
            "end_stop.travel" => &mut self.end_stop.travel,
            "end_stop.stiffness" => &mut self.end_stop.stiffness,
            _ => return None,
        })
    }

    /// Value of the real-valued parameter `name` (see [`PARAMETERS`]).
    pub fn get(&self, name: &str) -> Option<f64> {
        let mut c = self.clone();
        c.slot(name).map(|v| *v)
    }

    /// Set the real-valued parameter `name`; the value is checked by [`Self::validate`] later
    /// (cross-parameter checks need the whole set).
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), BearingError> {
        match self.slot(name) {
            Some(v) => {
                *v = value;
                Ok(())
            }
            None => Err(BearingError::UnknownParameter(name.to_string())),
        }
    }

    /// Check every value against [`PARAMETERS`] (finite, within bounds) and the
    /// cross-parameter conditions (pipe outer diameter > inner, hysteresis width < v_max/2,
    /// segments within [`SEGMENTS_MIN`, `SEGMENTS_MAX`]).
    pub fn validate(&self) -> Result<(), BearingError> {
        for info in PARAMETERS {
            let v = self.get(info.name).unwrap_or(f64::NAN);
            if !v.is_finite() {
                return Err(BearingError::InvalidParameter {
                    name: info.name,
                    value: v,
                    reason: "must be finite".into(),
                });
            }
            if v < info.min || v > info.max {
                return Err(BearingError::InvalidParameter {
                    name: info.name,
                    value: v,
                    reason: format!(
                        "outside the physical range [{}, {}] {}",
                        info.min, info.max, info.unit
                    ),
                });
            }
        }
        for (pipe, name) in [
            (&self.line.internal, "line.internal.outer_diameter"),
            (&self.line.external, "line.external.outer_diameter"),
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
                name: "piezo.hysteresis_width",
                value: self.piezo.hysteresis_width,
                reason: "must be below v_max / 2".into(),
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
        for info in PARAMETERS {
            let v = p.get(info.name).unwrap();
            assert!(
                v >= info.min && v <= info.max,
                "{} default {v} out of bounds",
                info.name
            );
            let mut q = p.clone();
            q.set(info.name, v * 0.5 + info.min * 0.5).unwrap();
            assert_eq!(q.get(info.name).unwrap(), v * 0.5 + info.min * 0.5);
        }
        assert!(p.clone().set("no.such", 1.0).is_err());
    }

    #[test]
    fn validate_rejects_bad_values() {
        let mut p = BearingParams::default();
        p.line.external.outer_diameter = 3.0e-3;
        assert!(matches!(
            p.validate(),
            Err(BearingError::InvalidParameter {
                name: "line.external.outer_diameter",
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
