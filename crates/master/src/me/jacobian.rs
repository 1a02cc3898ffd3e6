//! The Jacobian ∂ẋ/∂x of the Model Exchange components of a system together, assembled from
//! each component's own blocks instead of differencing the whole right-hand side.
//!
//! Component c has states x_c, inputs u_c fed by other ME components and outputs y_c that feed
//! them: ẋ_c = f_c(x_c, u_c), y_c = g_c(x_c, u_c), and u_d = y_c along a connection c → d. Its
//! blocks A_c = ∂f_c/∂x_c, B_c = ∂f_c/∂u_c, C_c = ∂g_c/∂x_c, D_c = ∂g_c/∂u_c come from the FMU's
//! directional derivatives where it provides them (exact; FMI 3.0 2.2.11, FMI 2.0 2.1.9), else
//! from forward differences of that component alone; either way the columns that share no row
//! of the declared dependencies are seeded together (Curtis, Powell & Reid 1974), and a block
//! without declared dependencies is dense. The system's Jacobian is the chain rule through the
//! connections: du/dx = C + D du/dx (evaluated along the connections until it settles, which
//! it does without an algebraic loop), J_c = A_c + B_c du_c/dx.
//!
//! The pattern of J is structural (the declared dependencies, which hold for every mode), so it
//! is fixed for the run: the solver colours it once and factorises it sparse or dense.

use super::system::MePart;
use crate::error::{Error, Result};
use crate::fmu::{Causality, Value, VarType};
use crate::system::System;

/// Relative step of a forward difference: the square root of the unit round-off balances
/// truncation (∝ δ) against cancellation (∝ ε/δ) (Dennis & Schnabel, 5.4).
fn fd_step() -> f64 {
    f64::EPSILON.sqrt()
}

/// One ME component's blocks.
struct Part {
    ci: usize,
    x0: usize,
    nx: usize,
    /// Directional derivatives from the FMU (else forward differences).
    exact: bool,
    /// Unknowns: the derivatives (value references, state order), then `outputs`.
    unknowns: Vec<u32>,
    /// Knowns for the FMU's directional derivative: the states, then the inputs.
    knowns: Vec<u32>,
    /// Float64 inputs fed by ME connections: (value reference, slot of the value).
    inputs: Vec<(u32, usize)>,
    /// Float64 outputs feeding ME connections.
    outputs: Vec<u32>,
    /// Per unknown row, the known columns it may depend on (0..nx states, then inputs), sorted.
    rows: Vec<Vec<usize>>,
    /// The values of `rows`, as last evaluated.
    vals: Vec<Vec<f64>>,
    /// The colour of each known column.
    colour: Vec<usize>,
    n_colours: usize,
    /// Scale of each input for its difference step: its nominal, else the source output's,
    /// else 1.
    input_scale: Vec<f64>,
}

/// An ME-to-ME Float64 connection: output `out` of part `from` feeds input `inp` of part `to`.
struct Link {
    from: usize,
    out: usize,
    to: usize,
    inp: usize,
}

/// What the Jacobian evaluations did.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct JacobianCounts {
    pub evaluations: u64,
    /// GetDirectionalDerivative calls.
    pub directional_calls: u64,
    /// Right-hand sides of single components for their differenced blocks.
    pub component_rhs: u64,
}

/// The assembled Jacobian of the ME components (see the module doc).
pub(crate) struct SystemJacobian {
    n: usize,
    parts: Vec<Part>,
    links: Vec<Link>,
    /// CSR pattern of J.
    pub(crate) row_ptr: Vec<usize>,
    pub(crate) cols: Vec<usize>,
    /// Values on the pattern, as last evaluated.
    pub(crate) vals: Vec<f64>,
    /// Nominal of every state (difference steps).
    nominals: Vec<f64>,
    pub(crate) counts: JacobianCounts,
}

/// Greedy colouring of the columns of a pattern given by rows: no two columns of a row share a
/// colour. Returns the colour of each of `ncols` columns and the number of colours.
fn colour_columns(rows: &[Vec<usize>], ncols: usize) -> (Vec<usize>, usize) {
    let mut col_rows: Vec<Vec<usize>> = vec![Vec::new(); ncols];
    for (r, cs) in rows.iter().enumerate() {
        for &c in cs {
            col_rows[c].push(r);
        }
    }
    let mut colour = vec![usize::MAX; ncols];
    let mut used = Vec::new();
    let mut n_colours = 0;
    for c in 0..ncols {
        used.clear();
        used.resize(n_colours + 1, false);
        for &r in &col_rows[c] {
            for &o in &rows[r] {
                if colour[o] != usize::MAX {
                    used[colour[o]] = true;
                }
            }
        }
        let k = used.iter().position(|u| !u).unwrap_or(n_colours);
        colour[c] = k;
        n_colours = n_colours.max(k + 1);
    }
    (colour, n_colours)
}

impl SystemJacobian {
    /// The blocks' patterns from the FMUs' declared dependencies, and J's.
    /// `me_links`: the ME-to-ME connections (from component, from vr, to component, to vr,
    /// slot of the value), Float64 only.
    pub(crate) fn new(
        sys: &System,
        me: &[MePart],
        me_links: &[(usize, u32, usize, u32, usize)],
    ) -> Self {
        let n: usize = me.iter().map(|p| p.nx).sum();
        let part_of = |ci: usize| me.iter().position(|p| p.ci == ci);
        let mut parts: Vec<Part> = Vec::with_capacity(me.len());
        for p in me {
            let mut inputs: Vec<(u32, usize)> = Vec::new();
            let mut outputs: Vec<u32> = Vec::new();
            for &(fc, fvr, tc, tvr, slot) in me_links {
                if tc == p.ci && !inputs.iter().any(|i| i.0 == tvr) {
                    inputs.push((tvr, slot));
                }
                if fc == p.ci && !outputs.contains(&fvr) {
                    outputs.push(fvr);
                }
            }
            parts.push(Self::part(sys, p, inputs, outputs, me_links));
        }
        let mut links = Vec::new();
        for &(fc, fvr, tc, tvr, _) in me_links {
            if let (Some(from), Some(to)) = (part_of(fc), part_of(tc)) {
                let out = parts[from].outputs.iter().position(|&v| v == fvr);
                let inp = parts[to].inputs.iter().position(|i| i.0 == tvr);
                if let (Some(out), Some(inp)) = (out, inp) {
                    links.push(Link { from, out, to, inp });
                }
            }
        }
        let mut j = SystemJacobian {
            n,
            parts,
            links,
            row_ptr: Vec::new(),
            cols: Vec::new(),
            vals: Vec::new(),
            nominals: vec![1.0; n],
            counts: JacobianCounts::default(),
        };
        j.build_pattern();
        j
    }

    fn part(
        sys: &System,
        p: &MePart,
        inputs: Vec<(u32, usize)>,
        outputs: Vec<u32>,
        me_links: &[(usize, u32, usize, u32, usize)],
    ) -> Part {
        let inst = &sys.components[p.ci].instance;
        let md = inst.md();
        let nx = p.nx;
        let nk = nx + inputs.len();
        // Columns of a variable index: a state, or one of the ME-fed inputs.
        let state_col = |v: usize| md.states.iter().position(|s| *s == Some(v));
        let input_col = |v: usize| {
            let vr = md.variables[v].value_reference;
            inputs.iter().position(|i| i.0 == vr).map(|k| nx + k)
        };
        let states_known = md.states.len() == nx && md.states.iter().all(Option::is_some);
        let all: Vec<usize> = (0..nk).collect();
        let map = |deps: &[usize], every_state: bool| -> Vec<usize> {
            let mut cols: Vec<usize> = if every_state {
                (0..nx).collect()
            } else {
                Vec::new()
            };
            for &d in deps {
                if let Some(c) = state_col(d).or_else(|| input_col(d)) {
                    cols.push(c);
                }
            }
            cols.sort_unstable();
            cols.dedup();
            cols
        };
        let mut rows: Vec<Vec<usize>> = Vec::with_capacity(nx + outputs.len());
        for i in 0..nx {
            rows.push(match md.derivative_dependencies.get(i) {
                Some(Some(deps)) if states_known => map(deps, false),
                _ => all.clone(),
            });
        }
        for &vr in &outputs {
            let var = md
                .variables
                .iter()
                .position(|v| v.value_reference == vr && v.causality == Causality::Output);
            let deps = var.and_then(|v| {
                md.output_dependencies
                    .iter()
                    .find(|(o, _)| *o == v)
                    .and_then(|(_, d)| d.as_ref())
            });
            rows.push(match deps {
                // A list that names no state is read as Co-Simulation's (its knowns are the
                // inputs alone, FMI 3.0 2.4.8): under Model Exchange the output may still be
                // computed from the states, so it is taken to depend on all of them.
                Some(deps) if states_known => {
                    let names_state = deps.iter().any(|&d| state_col(d).is_some());
                    map(deps, !names_state)
                }
                _ => all.clone(),
            });
        }
        let (colour, n_colours) = colour_columns(&rows, nk);
        let vals = rows.iter().map(|r| vec![0.0; r.len()]).collect();
        let exact = inst.provides_directional_derivatives() && states_known;
        let mut unknowns: Vec<u32> = md
            .derivatives
            .iter()
            .map(|&d| md.variables[d].value_reference)
            .collect();
        unknowns.extend(&outputs);
        let mut knowns: Vec<u32> = if states_known {
            md.states
                .iter()
                .map(|s| md.variables[s.unwrap_or(0)].value_reference)
                .collect()
        } else {
            Vec::new()
        };
        knowns.extend(inputs.iter().map(|i| i.0));
        let input_scale = inputs
            .iter()
            .map(|&(vr, _)| {
                let own = md
                    .variables
                    .iter()
                    .find(|v| v.value_reference == vr && v.causality == Causality::Input)
                    .and_then(|v| md.effective_nominal(v));
                let source = me_links
                    .iter()
                    .find(|l| l.2 == p.ci && l.3 == vr)
                    .and_then(|l| {
                        let smd = sys.components[l.0].instance.md();
                        smd.variables
                            .iter()
                            .find(|v| v.value_reference == l.1 && v.causality == Causality::Output)
                            .and_then(|v| smd.effective_nominal(v))
                    });
                own.or(source)
                    .filter(|s| s.is_finite() && *s > 0.0)
                    .unwrap_or(1.0)
            })
            .collect();
        Part {
            ci: p.ci,
            x0: p.x0,
            nx,
            exact,
            unknowns,
            knowns,
            inputs,
            outputs,
            rows,
            vals,
            colour,
            n_colours,
            input_scale,
        }
    }

    /// Whether every component gives its blocks exactly.
    pub(crate) fn describe(&self) -> String {
        let nnz = self.cols.len();
        let parts: Vec<String> = self
            .parts
            .iter()
            .map(|p| {
                format!(
                    "{} {} ({} colours)",
                    p.nx,
                    if p.exact { "exact" } else { "differenced" },
                    p.n_colours
                )
            })
            .collect();
        format!(
            "Jacobian assembled from the components' blocks [{}], {nnz} of {} entries",
            parts.join(", "),
            self.n * self.n
        )
    }

    pub(crate) fn set_nominals(&mut self, nominals: &[f64]) {
        if nominals.len() == self.n {
            self.nominals.copy_from_slice(nominals);
        }
    }

    /// J's pattern: the chain rule on the blocks' patterns.
    fn build_pattern(&mut self) {
        let n = self.n;
        // du/dx pattern of each part's inputs, as dense flags over the states.
        let mut du: Vec<Vec<Vec<bool>>> = self
            .parts
            .iter()
            .map(|p| vec![vec![false; n]; p.inputs.len()])
            .collect();
        for _ in 0..=self.links.len() {
            let mut changed = false;
            for l in &self.links {
                let p = &self.parts[l.from];
                let mut row = vec![false; n];
                for &c in &p.rows[p.nx + l.out] {
                    if c < p.nx {
                        row[p.x0 + c] = true;
                    } else {
                        for (r, &d) in row.iter_mut().zip(&du[l.from][c - p.nx]) {
                            *r |= d;
                        }
                    }
                }
                if du[l.to][l.inp] != row {
                    du[l.to][l.inp] = row;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let mut row_ptr = vec![0];
        let mut cols = Vec::new();
        let mut flags = vec![false; n];
        for (pi, p) in self.parts.iter().enumerate() {
            for i in 0..p.nx {
                flags.fill(false);
                for &c in &p.rows[i] {
                    if c < p.nx {
                        flags[p.x0 + c] = true;
                    } else {
                        for (f, &d) in flags.iter_mut().zip(&du[pi][c - p.nx]) {
                            *f |= d;
                        }
                    }
                }
                cols.extend((0..n).filter(|&k| flags[k]));
                row_ptr.push(cols.len());
            }
        }
        self.vals = vec![0.0; cols.len()];
        self.row_ptr = row_ptr;
        self.cols = cols;
    }

    /// y = J v on the pattern (a NaN in v reaches exactly the rows of its column's pattern,
    /// which is how the solver finds the pattern).
    pub(crate) fn mul(&self, v: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate() {
            let mut s = 0.0;
            for k in self.row_ptr[i]..self.row_ptr[i + 1] {
                s += self.vals[k] * v[self.cols[k]];
            }
            *yi = s;
        }
    }

    /// Evaluate J where the components are now (the caller has given them (t, x) and
    /// evaluated the connections there): `x` the states, `values` the connection slots.
    pub(crate) fn evaluate(&mut self, sys: &mut System, x: &[f64], values: &[Value]) -> Result<()> {
        self.counts.evaluations += 1;
        for pi in 0..self.parts.len() {
            if self.parts[pi].exact {
                self.exact_blocks(sys, pi)?;
            } else {
                self.differenced_blocks(sys, pi, x, values)?;
            }
            self.check_finite(sys, pi)?;
        }
        self.compose();
        Ok(())
    }

    /// A non-finite entry of a block is the component's fault (its right-hand side at the
    /// point was finite, or the solver would not ask for a Jacobian there): refused here, with
    /// the entry named, before it reaches the Newton matrix, whose LU would only spread it.
    fn check_finite(&self, sys: &System, pi: usize) -> Result<()> {
        let p = &self.parts[pi];
        for (r, (cols, vals)) in p.rows.iter().zip(&p.vals).enumerate() {
            let Some(q) = vals.iter().position(|v| !v.is_finite()) else {
                continue;
            };
            let comp = &sys.components[p.ci];
            let md = comp.md();
            let name = |vr: u32| {
                md.variables
                    .iter()
                    .find(|v| v.value_reference == vr && v.ty == VarType::Float64)
                    .map_or_else(|| format!("vr {vr}"), |v| v.name.clone())
            };
            let known = if p.knowns.is_empty() {
                format!("state {}", cols[q])
            } else {
                name(p.knowns[cols[q]])
            };
            return Err(Error::system(format!(
                "Model Exchange: {}'s {} Jacobian entry d {} / d {} is {} \
                 (the Newton matrix cannot be factorised)",
                comp.name,
                if p.exact {
                    "directional-derivative"
                } else {
                    "differenced"
                },
                name(p.unknowns[r]),
                known,
                vals[q]
            )));
        }
        Ok(())
    }

    fn exact_blocks(&mut self, sys: &mut System, pi: usize) -> Result<()> {
        let p = &mut self.parts[pi];
        let inst = &mut sys.components[p.ci].instance;
        let mut seed = vec![0.0; p.knowns.len()];
        let mut sens = vec![0.0; p.unknowns.len()];
        for k in 0..p.n_colours {
            for (s, &c) in seed.iter_mut().zip(&p.colour) {
                *s = if c == k { 1.0 } else { 0.0 };
            }
            inst.get_directional_derivative(&p.unknowns, &p.knowns, &seed, &mut sens)?;
            self.counts.directional_calls += 1;
            for (r, cols) in p.rows.iter().enumerate() {
                for (q, &c) in cols.iter().enumerate() {
                    if p.colour[c] == k {
                        p.vals[r][q] = sens[r];
                    }
                }
            }
        }
        Ok(())
    }

    fn differenced_blocks(
        &mut self,
        sys: &mut System,
        pi: usize,
        x: &[f64],
        values: &[Value],
    ) -> Result<()> {
        let p = &mut self.parts[pi];
        let nx = p.nx;
        let inst = &mut sys.components[p.ci].instance;
        let xc = &x[p.x0..p.x0 + nx];
        let in_vrs: Vec<u32> = p.inputs.iter().map(|i| i.0).collect();
        let u: Vec<f64> = p
            .inputs
            .iter()
            .map(|&(_, s)| match values[s] {
                Value::Float(v) => v,
                _ => 0.0,
            })
            .collect();
        let no = p.outputs.len();
        let mut f0 = vec![0.0; nx];
        let mut y0 = vec![0.0; no];
        inst.get_derivatives(&mut f0)?;
        inst.get_f64(&p.outputs, &mut y0)?;
        self.counts.component_rhs += 1;
        // Each known's value and its perturbed value: the step is sqrt(ε) times the larger of
        // its magnitude and its scale (state nominal, input scale), so that no known is moved
        // below its own scale; the quotient divides by the perturbation as represented.
        let base: Vec<f64> = xc.iter().chain(&u).copied().collect();
        let scale: Vec<f64> = self.nominals[p.x0..p.x0 + nx]
            .iter()
            .chain(&p.input_scale)
            .copied()
            .collect();
        let moved: Vec<f64> = base
            .iter()
            .zip(&scale)
            .map(|(b, s)| b + fd_step() * b.abs().max(*s))
            .collect();
        let mut xp = xc.to_vec();
        let mut up = u.clone();
        let mut f1 = vec![0.0; nx];
        let mut y1 = vec![0.0; no];
        for k in 0..p.n_colours {
            for (c, &col) in p.colour.iter().enumerate() {
                let v = if col == k { moved[c] } else { base[c] };
                if c < nx {
                    xp[c] = v;
                } else {
                    up[c - nx] = v;
                }
            }
            inst.set_continuous_states(&xp)?;
            if !in_vrs.is_empty() {
                inst.set_f64(&in_vrs, &up)?;
            }
            inst.get_derivatives(&mut f1)?;
            inst.get_f64(&p.outputs, &mut y1)?;
            self.counts.component_rhs += 1;
            for (r, cols) in p.rows.iter().enumerate() {
                let (a, b) = if r < nx {
                    (f1[r], f0[r])
                } else {
                    (y1[r - nx], y0[r - nx])
                };
                for (q, &c) in cols.iter().enumerate() {
                    if p.colour[c] == k {
                        p.vals[r][q] = (a - b) / (moved[c] - base[c]);
                    }
                }
            }
        }
        // Back to the point the caller left: the model is a function of (t, x, u).
        inst.set_continuous_states(xc)?;
        if !in_vrs.is_empty() {
            inst.set_f64(&in_vrs, &u)?;
        }
        Ok(())
    }

    /// J from the blocks by the chain rule (see the module doc).
    fn compose(&mut self) {
        let n = self.n;
        let mut du: Vec<Vec<Vec<f64>>> = self
            .parts
            .iter()
            .map(|p| vec![vec![0.0; n]; p.inputs.len()])
            .collect();
        for _ in 0..=self.links.len() {
            let mut changed = false;
            for l in &self.links {
                let p = &self.parts[l.from];
                let r = p.nx + l.out;
                let mut row = vec![0.0; n];
                for (&c, &v) in p.rows[r].iter().zip(&p.vals[r]) {
                    if c < p.nx {
                        row[p.x0 + c] += v;
                    } else {
                        for (a, &d) in row.iter_mut().zip(&du[l.from][c - p.nx]) {
                            *a += v * d;
                        }
                    }
                }
                if du[l.to][l.inp] != row {
                    du[l.to][l.inp] = row;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let mut work = vec![0.0; n];
        let mut i = 0;
        for (pi, p) in self.parts.iter().enumerate() {
            for r in 0..p.nx {
                work.fill(0.0);
                for (&c, &v) in p.rows[r].iter().zip(&p.vals[r]) {
                    if c < p.nx {
                        work[p.x0 + c] += v;
                    } else if v != 0.0 {
                        for (a, &d) in work.iter_mut().zip(&du[pi][c - p.nx]) {
                            *a += v * d;
                        }
                    }
                }
                for k in self.row_ptr[i]..self.row_ptr[i + 1] {
                    let c = self.cols[k];
                    self.vals[k] = work[c];
                }
                i += 1;
            }
        }
    }
}
