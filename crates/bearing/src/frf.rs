//! Frequency response of one axis, eq. (15)-(17): exact, from the distributed line's
//! dynamic stiffness, and of the lumped time-domain model (to compare the two).

use crate::error::BearingError;
use crate::law::LinearLaw;
use crate::line::{line_chain_exact, sections};
use crate::model::{AxisModel, Regime, StateLayout};
use crate::params::BearingParams;
use nalgebra::DMatrix;
use num_complex::Complex64 as C64;

/// Exact frequency response of one axis with the distributed line, eq. (15)-(17) solved
/// directly from the dynamic-stiffness matrix: H[out][in] with in = [T V_l, D_c, T V_r]
/// (forces on stack L, on the bearing, on stack R) and out = [X_l, X_b, X_r]
/// (X_l, X_r stack displacements into their lines, X_b along +axis). If the PID is enabled it
/// closes the loop (the inputs are then disturbance forces on the stacks).
/// `line` selects the chain matrix: `None` exact, `Some(n)` the N-term series (14).
/// A singular dynamic-stiffness matrix (an undamped resonance hit exactly) is an error: a zero
/// response would read as infinite stability margins.
pub fn frf(
    p: &BearingParams,
    omega: f64,
    line: Option<usize>,
) -> Result<[[C64; 3]; 3], BearingError> {
    let s = C64::new(0.0, omega);
    let secs = sections(p);
    let chain = match line {
        None => line_chain_exact(p, s),
        Some(n) => crate::line::line_chain_series(p, s, n),
    };
    let zm = chain.impedance();
    let aa = secs[0].area();
    let ab = secs[3].area();
    let kc = C64::new(p.plug.contact_stiffness, 0.0);
    let zero = C64::new(0.0, 0.0);
    // DOFs: 0 x_aL, 1 x_pL, 2 x_b, 3 x_pR, 4 x_aR. Q1 = s A_a x_a, Q2 = s A_b x_p,
    // P1 = z11 Q1 + z12 Q2 acts as −A_a P1 on the stack, P2 = z21 Q1 + z22 Q2 as +A_b P2 on
    // the plug.
    let mut d = [[zero; 5]; 5];
    let stack = s * s * p.piezo.mass + s * p.piezo.damping + p.piezo.stiffness;
    let plug = s * s * p.plug.mass + s * p.seal.damping + p.seal.stiffness;
    for (ia, ip, sg) in [(0usize, 1usize, 1.0f64), (4, 3, -1.0)] {
        d[ia][ia] += stack + aa * zm[0][0] * s * aa;
        d[ia][ip] += aa * zm[0][1] * s * ab;
        d[ip][ia] -= ab * zm[1][0] * s * aa;
        d[ip][ip] += plug - ab * zm[1][1] * s * ab + kc;
        // contact δ = x_p − sg x_b
        d[ip][2] -= kc * sg;
        d[2][ip] -= kc * sg;
        d[2][2] += kc;
    }
    d[2][2] += s * s * p.bearing.mass + s * 2.0 * p.isolator.damping + 2.0 * p.isolator.stiffness;
    // Right-hand sides: unit force on DOF 0 (stack L), 2 (bearing), 4 (stack R).
    let mut rhs = nalgebra::DMatrix::<C64>::zeros(5, 3);
    rhs[(0, 0)] = C64::new(1.0, 0.0);
    rhs[(2, 1)] = C64::new(1.0, 0.0);
    rhs[(4, 2)] = C64::new(1.0, 0.0);
    if p.control_on {
        // u_c = K_x(s) x_b + K_f(s) f_c (crate::law); stack L gets +u_c, stack R −u_c.
        let law = LinearLaw::of(p);
        let kx = law.k_x(s);
        d[0][2] -= kx;
        d[4][2] += kx;
        let kf = law.k_f(s);
        rhs[(0, 1)] += kf;
        rhs[(4, 1)] -= kf;
    }
    let m = nalgebra::DMatrix::<C64>::from_fn(5, 5, |i, j| d[i][j]);
    let inv = m.lu().solve(&rhs).ok_or_else(|| singular(omega))?;
    let outs = [0usize, 2, 4];
    let mut h = [[zero; 3]; 3];
    for (o, &io) in outs.iter().enumerate() {
        for (i, v) in h[o].iter_mut().enumerate() {
            *v = inv[(io, i)];
        }
    }
    Ok(h)
}

fn singular(omega: f64) -> BearingError {
    BearingError::Numerical(format!(
        "singular frequency response at ω = {omega} rad/s (an undamped resonance)"
    ))
}

/// Frequency response of the lumped state-space model (physical state) (all plugs in contact, unsaturated),
/// same convention as [`frf`], and like it an error where the system is singular.
pub fn frf_lumped(m: &AxisModel, omega: f64) -> Result<[[C64; 3]; 3], BearingError> {
    let (a, b) = m.continuous_physical(Regime::default());
    let n = m.layout.n;
    let s = C64::new(0.0, omega);
    let mut sys = DMatrix::<C64>::from_fn(n, n, |i, j| C64::new(-a[(i, j)], 0.0));
    for i in 0..n {
        sys[(i, i)] += s;
    }
    // inputs: [T V_l -> column 1 (d_L), D_c -> column 0, T V_r -> column 2]
    let bc = DMatrix::<C64>::from_fn(n, 3, |i, j| {
        let col = [1usize, 0, 2][j];
        C64::new(b[(i, col)], 0.0)
    });
    let x = sys.lu().solve(&bc).ok_or_else(|| singular(omega))?;
    let l = &m.layout;
    let outs = [StateLayout::XAL, l.xb, l.xar];
    let mut h = [[C64::new(0.0, 0.0); 3]; 3];
    for (o, &io) in outs.iter().enumerate() {
        for i in 0..3 {
            h[o][i] = x[(io, i)];
        }
    }
    Ok(h)
}
