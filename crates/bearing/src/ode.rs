//! The bearing as a hybrid ODE (Model Exchange): continuous states, their derivatives and the
//! event indicators of both axes, from the (A, B) of every regime that the stepping engine
//! discretises ([`crate::model::AxisModel::continuous_physical`]), with the regimes and the open vapour
//! cavities as discrete states (docs/physics.md, section 11).
//!
//! State: axis x then axis y, each in the physical layout of [`crate::model`], except at the
//! line nodes: node k's state is the equivalent pressure y_k = p_k − V_k/C_k (deviation from
//! the static p_0; V_k its cavity volume, C_k its compliance), so that the ODE integrates
//! C_k y_k = C_k p_k − V_k, the quantity the engine's cavity model conserves. While the node
//! is liquid, p_k = y_k and V_k = 0; while its cavity is open (a discrete flag),
//! p_k = p_v − p_0 is held and V_k = C_k (p_v − p_0 − y_k). Either way
//! ẏ_k = (q_in − q_out)/C_k: no node row of A holds a node column.
//!
//! Within a mode (regimes and cavity flags frozen) ẋ = A(regime) x_e + B(regime) [f_c, d_L,
//! d_R, 1], x_e the state with each open node's pressure held at p_v − p_0.
//!
//! Event indicators per axis ([`AXIS_INDICATORS`], one per node of line L and of line R, then
//! [`PLAY_INDICATORS`], below):
//! N_L, N_R (plug contact forces N_0 + k_c δ; lifted off below 0), u_lin − U, u_lin + U
//! (saturated above U, below −U), x_b − s_h, x_b + s_h (end stop beyond ±s_h) and
//! y_k − (p_v − p_0) (p_k − p_v while liquid, −V_k/C_k while a cavity is open; a cavity below 0).
//! An indicator whose mode cannot occur (controller off, end stop stiffness 0, cavitation off)
//! is the constant 1.
//!
//! These indicators are functions of the continuous state alone, not of the modes, so an event
//! update moves none of them: the modes [`ActiveAuxiliaryBearing::ode_update`] derives from the
//! state are a fixed point at once (the play operators', decided after the regimes, too: a
//! switch changes forces, not the rate of v_in), and the continuous state is the same before
//! and after (C·p − V and the mechanical states are continuous through every switch). An
//! indicator that is exactly 0 at the event decides by the sign of its rate (the side the
//! state moves to).
//!
//! Chattering (a mode that flips back at once). A switch of contact, end stop or cavity
//! changes forces, i.e. second derivatives of its indicator: the first derivative
//! (k_c (v_p ∓ v_b), v_b, (q_in − q_out)/C_k) is a function of the state and continuous
//! through the switch, so a crossing with a nonzero slope leaves the state on the new side and
//! the new mode cannot undo the switch at once; a grazing crossing (slope 0) switches back only
//! after the finite time the new mode's forces need. The saturation is the one switch that
//! changes its indicator's slope: saturated, the integrator stops (ż = 0), removing g_z x_b
//! from du_lin/dt. Where the rest of the slope lies between 0 and that term, neither mode
//! holds (a sliding motion on u_lin = ±U along which u_c = ±U and only z's rate is
//! undetermined): each switch is then an event at the importer's root-finding resolution, as
//! the engine's switches are at its 20 ns bisection grid, until the slope of the linear mode
//! turns; both approximate the sliding solution, and the interval is bounded by the time the
//! slope needs to change sign. No hysteresis band is added to any indicator: Model Exchange
//! and Co-Simulation switch at the same state.
//!
//! The play operator of `piezo.hysteresis` (section 3 of docs/physics.md) is a discrete state
//! of each stack ([`Play`]): its output y holds while |v_in − y| < r, and v_in drags it
//! (y = v_in ∓ r) once the band's edge is reached, until v_in turns. The stack sees the extra
//! force T (y − v_in) as a disturbance input, as in the engine. Indicators per stack (after the
//! line nodes): while y holds, v_in − y − r (dragged up above 0) and v_in − y + r (dragged down
//! below 0); while dragged up, v̇_in (released below 0) and 1; while dragged down, 1 and v̇_in
//! (released above 0); 1 and 1 with `piezo.hysteresis` off. These two depend on the mode (the
//! solver restarts at every event) and v̇_in on the inputs.

use crate::engine::{ActiveAuxiliaryBearing, BearingInput, VAPOUR_PRESSURE};
use crate::error::BearingError;
use crate::model::N_INPUTS;
use serde::{Deserialize, Serialize};

/// Event indicators per axis before the line nodes: N_L, N_R, u_lin − U, u_lin + U,
/// x_b − s_h, x_b + s_h.
pub const AXIS_INDICATORS: usize = 6;
/// Event indicators per axis after the line nodes: two per stack (L, R) for its play operator.
pub const PLAY_INDICATORS: usize = 4;

/// The play operators of the ODE, a discrete state: per axis and stack (L, R), 0 while the
/// output y holds (the engine's `hysteresis_voltage`), +1 while v_in drags it up
/// (y = v_in − r), −1 while v_in drags it down (y = v_in + r). All 0 with `piezo.hysteresis`
/// off. While dragged, the engine's stored y is the one it was dragged from; the event that
/// releases it stores y = v_in ∓ r.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Play {
    /// `drag[axis][stack]`: 0 holding, +1 dragged up, −1 dragged down.
    pub drag: [[i8; 2]; 2],
}

/// The open vapour cavities of the ODE, a discrete state: per axis, one flag per node of
/// line L then line R (the engine's order of cavity volumes).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Cavities {
    /// `open[axis][node]`: the node holds p_v with a cavity volume of C (p_v − p_0 − y).
    pub open: [Vec<bool>; 2],
}

impl ActiveAuxiliaryBearing {
    /// Number of continuous states, both axes.
    pub fn ode_len(&self) -> usize {
        2 * self.model.layout.n
    }

    /// Number of event indicators, both axes.
    pub fn ode_indicator_len(&self) -> usize {
        2 * self.indicators_per_axis()
    }

    fn indicators_per_axis(&self) -> usize {
        AXIS_INDICATORS + 2 * self.model.layout.nn + PLAY_INDICATORS
    }

    /// Checks `play` against the parameters: each mode −1, 0 or 1, all 0 without
    /// `piezo.hysteresis`.
    pub fn check_play(&self, play: &Play) -> Result<(), BearingError> {
        let flat = play.drag.iter().flatten();
        if let Some(d) = flat.clone().find(|d| !(-1..=1).contains(*d)) {
            return Err(BearingError::InvalidState(format!(
                "play operator mode {d} (each -1, 0 or 1)"
            )));
        }
        if !self.params.piezo.hysteresis && flat.into_iter().any(|&d| d != 0) {
            return Err(BearingError::InvalidState(
                "a dragged play operator with piezo.hysteresis off".into(),
            ));
        }
        Ok(())
    }

    /// The applied voltages v_in of an axis's stacks [V] and their rates [V/s] at the
    /// physical ODE rate `dx` of that axis (0 while saturated, or clamped to [0, v_max]).
    fn voltages_and_rates(&self, axis: usize, dx: &[f64]) -> ([f64; 2], [f64; 2]) {
        let m = &self.model;
        let vin = self.stack_voltages(self.control_signal(axis));
        let du = if self.params.control_on && self.state.mode[axis].sat == 0 {
            let rate: Vec<f64> = dx.iter().zip(&m.scale).map(|(d, s)| d * s).collect();
            m.switching_rates(&rate)[2]
        } else {
            0.0
        };
        let t = self.params.piezo.transform_ratio;
        let vmax = self.params.piezo.max_voltage;
        let free = |v: f64| v > 0.0 && v < vmax;
        let rate = [
            if free(vin[0]) { du / t } else { 0.0 },
            if free(vin[1]) { -du / t } else { 0.0 },
        ];
        (vin, rate)
    }

    /// The play operator's output y of a stack in mode `drag` at the applied voltage `vin`.
    fn play_output(&self, axis: usize, side: usize, drag: i8, vin: f64) -> f64 {
        let r = self.params.piezo.hysteresis_width;
        match drag {
            1 => vin - r,
            -1 => vin + r,
            _ => self.state.hysteresis_voltage[axis][side],
        }
    }

    /// Index of `i` in the ODE state if it is a line node: (axis-local node index into the
    /// cavity vector, node compliance).
    fn node_of(&self, i: usize) -> Option<(usize, f64)> {
        let l = &self.model.layout;
        [l.line_l, l.line_r]
            .into_iter()
            .enumerate()
            .find(|&(_, ls)| (ls..ls + l.nn).contains(&i))
            .map(|(side, ls)| (side * l.nn + i - ls, self.model.line.node_c[i - ls]))
    }

    /// The cavities open in the engine's state (V_k > 0).
    pub fn cavities_open(&self) -> Cavities {
        Cavities {
            open: self
                .state
                .cavity
                .clone()
                .map(|c| c.iter().map(|&v| v > 0.0).collect()),
        }
    }

    /// [`Self::cavities_open`] into `c`, reusing its vectors (after every step of a
    /// Co-Simulation, where the flags follow the volumes).
    pub fn cavities_open_into(&self, c: &mut Cavities) {
        for (flags, volumes) in c.open.iter_mut().zip(&self.state.cavity) {
            if flags.len() == volumes.len() {
                for (f, &v) in flags.iter_mut().zip(volumes) {
                    *f = v > 0.0;
                }
            } else {
                flags.clear();
                flags.extend(volumes.iter().map(|&v| v > 0.0));
            }
        }
    }

    /// The ODE state x of the engine's (state, cavity) representation.
    pub fn ode_state(&self, x: &mut [f64]) {
        let n = self.model.layout.n;
        for axis in 0..2 {
            let s = self.xi(axis);
            for i in 0..n {
                let mut v = self.model.ph(s, i);
                if let Some((k, c)) = self.node_of(i) {
                    v -= self.state.cavity[axis][k] / c;
                }
                x[axis * n + i] = v;
            }
        }
    }

    /// Checks `open` against this engine: its lengths, no cavity without `line.cavitation`, and
    /// every node with a cavity volume flagged open (the representation of
    /// [`Self::set_ode_state`]).
    pub fn check_cavities(&self, open: &Cavities) -> Result<(), BearingError> {
        let nodes = 2 * self.model.layout.nn;
        for axis in 0..2 {
            let name = ["x", "y"][axis];
            let f = &open.open[axis];
            if f.len() != nodes {
                return Err(BearingError::InvalidState(format!(
                    "cavity flags of axis {name}: {} entries, the lines have {nodes} nodes",
                    f.len()
                )));
            }
            if !self.params.line.cavitation && f.iter().any(|&o| o) {
                return Err(BearingError::InvalidState(format!(
                    "an open cavity on axis {name} with line.cavitation off"
                )));
            }
            if let Some(k) = (0..nodes).find(|&k| self.state.cavity[axis][k] > 0.0 && !f[k]) {
                return Err(BearingError::InvalidState(format!(
                    "node {k} of axis {name} holds a cavity volume but is flagged liquid"
                )));
            }
        }
        Ok(())
    }

    /// Sets the engine's (state, cavity) from the ODE state x and the cavity flags: a liquid
    /// node has p = y and no cavity; an open one holds p_v with V = C (p_v − p_0 − y), or,
    /// beyond its indicator's zero (V < 0, between a root and the event), p = y and no volume,
    /// so the engine's state stays one that stepping reaches. The regimes are kept. A refusal
    /// (wrong length, a non-finite entry) leaves the engine as it was.
    pub fn set_ode_state(&mut self, x: &[f64], open: &Cavities) -> Result<(), BearingError> {
        if x.len() != self.ode_len() {
            return Err(BearingError::Numerical(format!(
                "ODE state length {} does not match the model ({})",
                x.len(),
                self.ode_len()
            )));
        }
        if let Some((i, &v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(BearingError::NonFinite {
                what: "state",
                index: i,
                value: v,
            });
        }
        self.check_flag_lengths(open)?;
        let n = self.model.layout.n;
        let held = VAPOUR_PRESSURE - self.model.static_pressure();
        for axis in 0..2 {
            // Every entry of ξ is set below: ξ is the running state from here on.
            self.make_physical(axis);
            for i in 0..n {
                let mut v = x[axis * n + i];
                if let Some((k, c)) = self.node_of(i) {
                    let volume = c * (held - v);
                    let cav = &mut self.state.cavity[axis][k];
                    *cav = 0.0;
                    if open.open[axis][k] && volume > 0.0 {
                        *cav = volume;
                        v = held;
                    }
                }
                self.state.xi[axis][i] = v * self.model.scale[i];
            }
        }
        Ok(())
    }

    fn check_flag_lengths(&self, open: &Cavities) -> Result<(), BearingError> {
        let nodes = 2 * self.model.layout.nn;
        match open.open.iter().position(|f| f.len() != nodes) {
            Some(axis) => Err(BearingError::InvalidState(format!(
                "cavity flags of axis {axis}: {} entries, the lines have {nodes} nodes",
                open.open[axis].len()
            ))),
            None => Ok(()),
        }
    }

    /// ẋ at the engine's state, regimes and the cavity flags frozen, at the inputs of this
    /// instant.
    pub fn ode_derivatives(
        &self,
        open: &Cavities,
        play: &Play,
        input: &BearingInput,
        dx: &mut [f64],
    ) -> Result<(), BearingError> {
        self.check_flag_lengths(open)?;
        let n = self.model.layout.n;
        let held = VAPOUR_PRESSURE - self.model.static_pressure();
        for axis in 0..2 {
            let (a, b) = self.model.physical(self.state.mode[axis]);
            let mut u: [f64; N_INPUTS] = [
                input.contact_force[axis],
                input.actuator_disturbance[2 * axis],
                input.actuator_disturbance[2 * axis + 1],
                1.0,
            ];
            if self.params.piezo.hysteresis {
                // The play operator's lag: the extra stack force T (y − v_in) (eq. (6)).
                let t = self.params.piezo.transform_ratio;
                let vin = self.stack_voltages(self.control_signal(axis));
                for side in 0..2 {
                    let y = self.play_output(axis, side, play.drag[axis][side], vin[side]);
                    u[1 + side] += t * (y - vin[side]);
                }
            }
            let out = &mut dx[axis * n..(axis + 1) * n];
            out.fill(0.0);
            let s = self.xi(axis);
            // Column by column over the contiguous column-major storage (the loop vectorises).
            for (j, col) in a.as_slice().chunks_exact(n).enumerate() {
                let xj = match self.node_of(j) {
                    Some((k, _)) if open.open[axis][k] => held,
                    _ => self.model.ph(s, j),
                };
                if xj != 0.0 {
                    for (o, &aij) in out.iter_mut().zip(col) {
                        *o += aij * xj;
                    }
                }
            }
            for (&uj, col) in u.iter().zip(b.as_slice().chunks_exact(n)) {
                if uj != 0.0 {
                    for (o, &bij) in out.iter_mut().zip(col) {
                        *o += bij * uj;
                    }
                }
            }
        }
        Ok(())
    }

    /// The event indicators at the engine's state, the modes and the inputs (module docs for
    /// the list and signs).
    pub fn ode_indicators(
        &self,
        open: &Cavities,
        play: &Play,
        input: &BearingInput,
        z: &mut [f64],
    ) -> Result<(), BearingError> {
        let m = &self.model;
        let l = &m.layout;
        let per_axis = self.indicators_per_axis();
        let mut dx = Vec::new();
        if self.params.piezo.hysteresis {
            dx.resize(self.ode_len(), 0.0);
            self.ode_derivatives(open, play, input, &mut dx)?;
        }
        for axis in 0..2 {
            let zi = &mut z[axis * per_axis..(axis + 1) * per_axis];
            let sw = m.switching_functions(self.xi(axis));
            zi[..AXIS_INDICATORS].copy_from_slice(&sw);
            self.disable_impossible(zi);
            for (side, ls) in [l.line_l, l.line_r].into_iter().enumerate() {
                for k in 0..l.nn {
                    let j = side * l.nn + k;
                    zi[AXIS_INDICATORS + j] = if self.params.line.cavitation {
                        let y = m.ph(self.xi(axis), ls + k)
                            - self.state.cavity[axis][j] / m.line.node_c[k];
                        y - self.held_pressure()
                    } else {
                        1.0
                    };
                }
            }
            let zp = &mut zi[AXIS_INDICATORS + 2 * l.nn..];
            zp.fill(1.0);
            if self.params.piezo.hysteresis {
                let n = l.n;
                let (vin, rate) = self.voltages_and_rates(axis, &dx[axis * n..(axis + 1) * n]);
                let r = self.params.piezo.hysteresis_width;
                for side in 0..2 {
                    let y = self.state.hysteresis_voltage[axis][side];
                    let pair = &mut zp[2 * side..2 * side + 2];
                    match play.drag[axis][side] {
                        1 => pair[0] = rate[side],
                        -1 => pair[1] = rate[side],
                        _ => {
                            pair[0] = vin[side] - y - r;
                            pair[1] = vin[side] - y + r;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// The constant 1 for the indicators of a mode that cannot occur.
    fn disable_impossible(&self, zi: &mut [f64]) {
        if !self.params.control_on {
            zi[2] = 1.0;
            zi[3] = 1.0;
        }
        if self.params.end_stop.stiffness == 0.0 {
            zi[4] = 1.0;
            zi[5] = 1.0;
        }
    }

    /// The held pressure deviation p_v − p_0 of an open cavity [Pa].
    fn held_pressure(&self) -> f64 {
        VAPOUR_PRESSURE - self.model.static_pressure()
    }

    /// Event update: the regimes ([`crate::model::AxisModel::regime_of`], iterated to its
    /// fixed point) and the cavity flags (open where y < p_v − p_0, with `line.cavitation`)
    /// that the state calls for; the engine's representation follows the new flags, the ODE
    /// state is unchanged. An indicator that is exactly 0 (a root the solver located exactly,
    /// which CVode, for one, then leaves out of its root finding at the restart) counts with
    /// the sign of its rate at `input`: the mode is that of the side the state moves to.
    /// Returns whether a mode changed.
    pub fn ode_update(
        &mut self,
        open: &mut Cavities,
        play: &mut Play,
        input: &BearingInput,
    ) -> Result<bool, BearingError> {
        self.check_flag_lengths(open)?;
        // The regimes may change below: ξ, which does not depend on them, is the running state.
        for axis in 0..2 {
            self.make_physical(axis);
        }
        let n = self.model.layout.n;
        let mut x = vec![0.0; self.ode_len()];
        self.ode_state(&mut x);
        let mut dx = vec![0.0; self.ode_len()];
        self.ode_derivatives(open, play, input, &mut dx)?;
        let m = &self.model;
        let l = &m.layout;
        let held = self.held_pressure();
        let cavitation = self.params.line.cavitation;
        let mut changed = false;
        let mut flipped = false;
        for axis in 0..2 {
            let rate: Vec<f64> = (0..n).map(|i| dx[axis * n + i] * m.scale[i]).collect();
            let z = m.switching_functions(&self.state.xi[axis]);
            let dz = m.switching_rates(&rate);
            let z: [f64; AXIS_INDICATORS] =
                std::array::from_fn(|i| if z[i] != 0.0 { z[i] } else { dz[i] });
            let mut r = self.state.mode[axis];
            // regime_of depends on the previous regime only through the saturation, whose
            // next value is final after one pass; the bound is a guard, not a tolerance.
            for _ in 0..4 {
                let next = m.regime_of(&z, r);
                if next == r {
                    break;
                }
                r = next;
            }
            changed |= r != self.state.mode[axis];
            self.state.mode[axis] = r;
            for (side, ls) in [l.line_l, l.line_r].into_iter().enumerate() {
                for k in 0..l.nn {
                    let i = axis * n + ls + k;
                    let zk = x[i] - held;
                    let zk = if zk != 0.0 { zk } else { dx[i] };
                    let now = cavitation && zk < 0.0;
                    let flag = &mut open.open[axis][side * l.nn + k];
                    flipped |= now != *flag;
                    *flag = now;
                }
            }
        }
        if flipped {
            // The engine's (p, V) of a node follows its flag; y is unchanged.
            self.set_ode_state(&x, open)?;
        }
        let dragged = self.params.piezo.hysteresis && self.update_play(open, play, input)?;
        Ok(changed || flipped || dragged)
    }

    /// The play operators' modes at the new regimes and flags (the rate of v_in depends on the
    /// saturation): a stack holding its output is dragged where v_in has reached the band's
    /// edge moving outwards (beyond the edge moving inwards: y is put on the edge and held); a
    /// dragged one is released where v_in turns or stops, storing y = v_in ∓ r, and with r = 0
    /// dragged the other way at once where v_in turns. One pass is the fixed point: a release
    /// leaves v_in at the edge it left, moving inwards or not at all.
    fn update_play(
        &mut self,
        open: &Cavities,
        play: &mut Play,
        input: &BearingInput,
    ) -> Result<bool, BearingError> {
        let n = self.model.layout.n;
        let r = self.params.piezo.hysteresis_width;
        let mut dx = vec![0.0; self.ode_len()];
        self.ode_derivatives(open, play, input, &mut dx)?;
        let mut changed = false;
        for axis in 0..2 {
            let (vin, rate) = self.voltages_and_rates(axis, &dx[axis * n..(axis + 1) * n]);
            for side in 0..2 {
                let drag = &mut play.drag[axis][side];
                let y = &mut self.state.hysteresis_voltage[axis][side];
                let (v, dv) = (vin[side], rate[side]);
                let turned = |d: i8| {
                    if r == 0.0 && dv * (d as f64) < 0.0 {
                        -d
                    } else {
                        0
                    }
                };
                let next = match *drag {
                    d @ (1 | -1) if dv * (d as f64) <= 0.0 => {
                        *y = v - d as f64 * r;
                        turned(d)
                    }
                    // Beyond the band's edge (a state set from outside, or an engine's,
                    // whose play lags by a substep), the play puts y on the edge first.
                    0 => {
                        let (up, down) = (v - *y - r, v - *y + r);
                        if up > 0.0 || (up == 0.0 && dv > 0.0) {
                            if dv > 0.0 {
                                1
                            } else {
                                *y = v - r;
                                changed = true;
                                0
                            }
                        } else if down < 0.0 || (down == 0.0 && dv < 0.0) {
                            if dv < 0.0 {
                                -1
                            } else {
                                *y = v + r;
                                changed = true;
                                0
                            }
                        } else {
                            0
                        }
                    }
                    d => d,
                };
                changed |= next != *drag;
                *drag = next;
            }
        }
        Ok(changed)
    }
}
