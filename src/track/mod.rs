//! The flexible track: a ring of Euler–Bernoulli (or Timoshenko) beam elements and the layers under it
//! (docs/model.md#track), assembled into sparse mass, damping and stiffness matrices.

pub mod approach_slab;
pub mod beam;
pub mod bending;
pub mod description;
pub mod hanging;
pub mod probes;
pub mod segments;
pub mod types;

pub use approach_slab::ApproachSlabConfig;
pub use description::{Attachment, BeamSection, Extent, GapSupport, Layer, Profile, Shear, Support, TrackDescription};
pub use hanging::HangingSleeperConfig;
pub use probes::{SupportForces, SupportKind, TrackProbes};
pub use segments::{SegmentConfig, SettlementConfig, SettlementShape, Side, TransitionConfig};
pub use types::{
    BallastSupportLength, BallastedTrack, BeamTheory, EmbeddedRail, RailConfig, SlabOnPiles, TrackConfig, TrackKind,
};

use std::sync::Arc;

use crate::error::{Error, Result};
use crate::linalg::envelope::{EnvelopeCholesky, EnvelopeStructure};
use crate::linalg::sparse::{MassDampingStiffness, MatrixKind};

/// Where a point of the rail lies on the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RailPoint {
    /// Left node of the element holding the point (0..elements).
    pub node: usize,
    /// Right node (`node + 1`, wrapping round the ring).
    pub next: usize,
    /// Shape functions for `[w_node, theta_node, w_next, theta_next]`.
    pub shape: [f64; 4],
    /// The track DOFs of `[w_node, theta_node, w_next, theta_next]`.
    pub dofs: [usize; 4],
}

impl RailPoint {
    /// The four rail DOF indices of the element.
    pub fn dofs(&self) -> [usize; 4] {
        self.dofs
    }

    /// Rail deflection at the point.
    pub fn interpolate(&self, u: &[f64]) -> f64 {
        self.dofs().iter().zip(&self.shape).map(|(&d, &n)| n * u[d]).sum()
    }
}

/// An assembled track on a ring.
#[derive(Clone, Debug)]
pub struct TrackModel {
    pub description: TrackDescription,
    /// Number of free DOFs (after rigid supports are removed).
    pub ndof: usize,
    /// Mass, damping and stiffness on the free DOFs.
    pub matrices: MassDampingStiffness,
    /// The envelope of the matrices in ring order, the structure of every factor of the track.
    pub envelope: Arc<EnvelopeStructure>,
    /// The structure repeats every this many elements round the ring (divides `elements`).
    pub period_elements: usize,
    /// The probes of the supports' forces under a wheel (docs/model.md#outputs-along-the-track).
    pub probes: TrackProbes,
    /// The free DOFs `[w, theta]` of every rail node. All free DOFs are numbered along the ring
    /// (by position, then layer), so that the track matrices are a band.
    pub rail_dofs: Vec<[usize; 2]>,
    /// The free DOFs `[w, theta]` of every node of every beam layer (`usize::MAX`: not free),
    /// empty for a masses layer.
    pub beam_dofs: Vec<Vec<[usize; 2]>>,
    /// The constant load of the settled ground on the free DOFs (empty: no settlement;
    /// docs/model.md#settlement).
    pub settlement_load: Vec<f64>,
    /// The springs that push only after a gap closes (docs/model.md#hanging-sleepers).
    pub gaps: Vec<GapSpring>,
    /// The continuous supports on the rail, for its bending moment under a wheel.
    pub(crate) rail_foundations: Vec<bending::RailFoundation>,
}

/// A gap support on a free DOF: force `stiffness_n_m max(u[dof] - gap_m, 0)` upward on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GapSpring {
    pub dof: usize,
    pub stiffness_n_m: f64,
    pub gap_m: f64,
    /// Where the sleeper is on the ring, and half its bay (half the sleeper spacing): a wheel
    /// within the bay reads the gap's force as its ballast force.
    pub position_m: f64,
    pub half_bay_m: f64,
}

impl GapSpring {
    /// Force (N, pushing the mass up) and its derivative by the compression `u - gap`.
    #[inline]
    pub fn force_and_stiffness(&self, compression_m: f64) -> (f64, f64) {
        if compression_m > 0.0 {
            (self.stiffness_n_m * compression_m, self.stiffness_n_m)
        } else {
            (0.0, 0.0)
        }
    }
}

/// Full (unconstrained) DOF numbering: beam layers first, each `2 * elements` DOFs, node-major;
/// then masses layers.
struct Numbering {
    base: Vec<usize>,
    /// Number of DOFs.
    total: usize,
    elements: usize,
    /// The ring positions of the masses of each masses layer (empty for a beam layer).
    mass_positions: Vec<Vec<f64>>,
}

use description::whole;

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

impl TrackModel {
    /// Validates and assembles a description.
    pub fn assemble(d: &TrackDescription) -> Result<TrackModel> {
        match d.layers.first() {
            Some(Layer::Beam { .. }) => {}
            _ => return Err(Error::invalid("track.layers[0]", "layer 0 must be the rail beam")),
        }
        let numbering = Numbering::new(d)?;
        let constrained = removed_dofs(d, &numbering)?;
        let period = period_elements(d);
        let (free, ndof) = ring_numbering(d, &numbering, &constrained)?;
        let (rigid, pile_row) = rigid_probes(d, &numbering)?;
        let mut assembly = Assembly {
            free: &free,
            blocks: Vec::new(),
            points: Vec::new(),
            load: vec![0.0; ndof],
            settled: false,
            pile_row: &pile_row,
            reactions: Vec::new(),
        };
        add_layers(d, &numbering, &mut assembly)?;
        let (discrete, continuous) = add_supports(d, &numbering, &mut assembly)?;
        let settlement_load = if assembly.settled { std::mem::take(&mut assembly.load) } else { Vec::new() };
        let (reaction_start, reaction_entries) =
            reaction_rows(std::mem::take(&mut assembly.reactions), rigid_count(&pile_row));
        let probes = TrackProbes { discrete, rigid, continuous, reaction_start, reaction_entries };
        let matrices = assembly.into_matrices(ndof);
        let ring_order: Vec<usize> = (0..ndof).collect();
        let envelope = Arc::new(EnvelopeStructure::new(matrices.pattern(), &ring_order)?);

        let n = d.elements;
        let rail_dofs = (0..n).map(|i| [free[2 * i], free[2 * i + 1]]).collect();
        let beam_dofs = d
            .layers
            .iter()
            .enumerate()
            .map(|(l, layer)| match layer {
                Layer::Beam { .. } => {
                    let b = numbering.base[l];
                    (0..n).map(|i| [free[b + 2 * i], free[b + 2 * i + 1]]).collect()
                }
                Layer::Masses { .. } => Vec::new(),
            })
            .collect();
        let mut gaps = Vec::with_capacity(d.gaps.len());
        for (g, gap) in d.gaps.iter().enumerate() {
            let (dof, position_m, half_bay_m) = match d.layers.get(gap.layer) {
                Some(Layer::Masses { spacing_m, .. }) if gap.mass < numbering.mass_positions[gap.layer].len() => (
                    free[numbering.base[gap.layer] + gap.mass],
                    numbering.mass_positions[gap.layer][gap.mass].rem_euclid(d.ring_length_m),
                    0.5 * spacing_m,
                ),
                _ => {
                    return Err(Error::invalid(
                        format!("track.gaps[{g}]"),
                        "a gap support needs a mass of a masses layer",
                    ))
                }
            };
            gaps.push(GapSpring { dof, stiffness_n_m: gap.stiffness_n_m, gap_m: gap.gap_m, position_m, half_bay_m });
        }
        Ok(TrackModel {
            gaps,
            rail_foundations: bending::rail_foundations(d),
            description: d.clone(),
            ndof,
            matrices,
            envelope,
            period_elements: period,
            probes,
            rail_dofs,
            beam_dofs,
            settlement_load,
        })
    }

    /// Factors `weights[0] M + weights[1] C + weights[2] K` (in ring order: the DOF order).
    pub fn factor(&self, weights: [f64; 3]) -> Result<EnvelopeCholesky> {
        EnvelopeCholesky::factor(&self.envelope, &self.matrices.combination(weights))
    }

    /// Number of rail nodes (= elements).
    pub fn nodes(&self) -> usize {
        self.description.elements
    }

    /// Locates ring position `x` (any real; wrapped) on the rail mesh.
    pub fn rail_point(&self, x: f64) -> RailPoint {
        let n = self.description.elements;
        let le = self.description.element_length_m();
        let xr = x.rem_euclid(self.description.ring_length_m);
        let s = xr / le;
        let node = (s.floor() as usize).min(n - 1);
        let xi = (s - node as f64).clamp(0.0, 1.0);
        let next = (node + 1) % n;
        let ([a, b], [c, d]) = (self.rail_dofs[node], self.rail_dofs[next]);
        RailPoint { node, next, shape: self.description.beam_shape_functions(0, node, xi), dofs: [a, b, c, d] }
    }
}

/// What one free track DOF is: its layer, the node (beam layer) or mass (masses layer) it
/// belongs to, and whether it is a rotation `theta` of a beam node (docs/model.md#beam-elements).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DofSite {
    pub layer: usize,
    /// Node of a beam layer (0..elements) or mass of a masses layer (in ring order).
    pub index: usize,
    pub rotation: bool,
}

impl TrackModel {
    /// The site of every free DOF (index: the free DOF), recomputed from the description.
    pub fn dof_sites(&self) -> Result<Vec<DofSite>> {
        let d = &self.description;
        let numbering = Numbering::new(d)?;
        let constrained = removed_dofs(d, &numbering)?;
        let (free, ndof) = ring_numbering(d, &numbering, &constrained)?;
        let mut sites = vec![DofSite { layer: 0, index: 0, rotation: false }; ndof];
        for (l, layer) in d.layers.iter().enumerate() {
            let count = match layer {
                Layer::Beam { .. } => 2 * d.elements,
                Layer::Masses { .. } => numbering.mass_positions[l].len(),
            };
            for i in 0..count {
                let f = free[numbering.base[l] + i];
                if f != usize::MAX {
                    sites[f] = match layer {
                        Layer::Beam { .. } => DofSite { layer: l, index: i / 2, rotation: i % 2 == 1 },
                        Layer::Masses { .. } => DofSite { layer: l, index: i, rotation: false },
                    };
                }
            }
        }
        Ok(sites)
    }
}

impl Numbering {
    /// Numbers the DOFs of every layer.
    fn new(d: &TrackDescription) -> Result<Self> {
        let n = d.elements;
        let ring = d.ring_length_m;
        let mut base = Vec::with_capacity(d.layers.len());
        let mut mass_positions = Vec::with_capacity(d.layers.len());
        let mut total = 0;
        for (l, layer) in d.layers.iter().enumerate() {
            base.push(total);
            let positions = match layer {
                Layer::Beam { .. } => Vec::new(),
                Layer::Masses { spacing_m, offset_m, extent, .. } => {
                    points_on(extent, *spacing_m, *offset_m, ring, &format!("track.layers[{l}]"))?
                }
            };
            total += match layer {
                Layer::Beam { .. } => 2 * n,
                Layer::Masses { .. } => positions.len(),
            };
            mass_positions.push(positions);
        }
        Ok(Numbering { base, total, elements: n, mass_positions })
    }

    /// The DOFs `[w, theta]` of element `e`'s two nodes in beam layer `layer`.
    fn element_dofs(&self, layer: usize, e: usize) -> [usize; 4] {
        let b = self.base[layer];
        let e2 = (e + 1) % self.elements;
        [b + 2 * e, b + 2 * e + 1, b + 2 * e2, b + 2 * e2 + 1]
    }
}

/// The DOFs that are not free (in the full numbering): those rigid supports hold, and the nodes
/// of a beam layer that no element of its extent reaches.
fn removed_dofs(d: &TrackDescription, numbering: &Numbering) -> Result<Vec<bool>> {
    let n = d.elements;
    let le = d.element_length_m();
    let ring = d.ring_length_m;
    let mut constrained = vec![false; numbering.total];
    for (l, layer) in d.layers.iter().enumerate() {
        if let Layer::Beam { extent: extent @ Extent::Span { .. }, .. } = layer {
            for node in 0..n {
                let previous = (node + n - 1) % n;
                if !extent.holds_element(node, le, ring) && !extent.holds_element(previous, le, ring) {
                    let b = numbering.base[l] + 2 * node;
                    constrained[b] = true;
                    constrained[b + 1] = true;
                }
            }
        }
    }
    for s in &d.supports {
        if let Support::Rigid { layer, spacing_m, offset_m, extent } = s {
            if *layer == 0 {
                return Err(Error::invalid("track.supports", "the rail cannot be rigidly supported"));
            }
            if !matches!(d.layers.get(*layer), Some(Layer::Beam { .. })) {
                return Err(Error::invalid("track.supports", "rigid supports need a beam layer"));
            }
            for x in points_on(extent, *spacing_m, *offset_m, ring, "track.supports.spacing_m")? {
                let node = whole(x / le).ok_or_else(|| {
                    Error::invalid(
                        "track.slab.pile_offset_m",
                        format!("rigid supports must stand on mesh nodes (every {le} m)"),
                    )
                })? % n;
                constrained[numbering.base[*layer] + 2 * node] = true;
            }
        }
    }
    Ok(constrained)
}

/// The number of elements after which the structure repeats round the ring: the least common
/// multiple of every spacing in elements (the whole ring if one is no whole number of elements,
/// or the multiple does not divide the ring).
pub(crate) fn period_elements(d: &TrackDescription) -> usize {
    let n = d.elements;
    if !d.is_uniform() {
        return n;
    }
    let le = d.element_length_m();
    let mut period = 1usize;
    let mut periodic = true;
    let mut note_spacing = |spacing: f64| match whole(spacing / le) {
        Some(p) if p > 0 => period = period / gcd(period, p) * p,
        _ => periodic = false,
    };
    for layer in &d.layers {
        if let Layer::Masses { spacing_m, .. } = layer {
            note_spacing(*spacing_m);
        }
    }
    for s in &d.supports {
        match s {
            Support::Discrete { spacing_m, .. } | Support::Rigid { spacing_m, .. } => note_spacing(*spacing_m),
            Support::Continuous { .. } => {}
        }
    }
    if !periodic || n % period != 0 {
        period = n;
    }
    period
}

/// Numbers the free DOFs along the ring: `free[full DOF]` (`usize::MAX` for a removed one), and
/// their number.
fn ring_numbering(d: &TrackDescription, numbering: &Numbering, constrained: &[bool]) -> Result<(Vec<usize>, usize)> {
    let n = d.elements;
    let le = d.element_length_m();
    let ring = d.ring_length_m;
    let total = numbering.total;
    // Free DOFs numbered along the ring, by (position, layer, DOF within the node): the track
    // matrices are then a band, closed by the DOFs numbered last, which couple to both ends
    // (see linalg/envelope.rs). The numbering starts at node 1 and ends with node 0, which
    // holds the first pile (one DOF fewer to close the ring); a mass sorts a quarter element
    // before the node at its position.
    let mut keyed: Vec<(f64, usize, usize, usize)> = Vec::with_capacity(total);
    for (l, layer) in d.layers.iter().enumerate() {
        let b = numbering.base[l];
        match layer {
            Layer::Beam { .. } => {
                for i in 0..2 * n {
                    keyed.push((((i / 2) as f64 - 0.5) * le, l, i % 2, b + i));
                }
            }
            Layer::Masses { .. } => {
                for (k, x) in numbering.mass_positions[l].iter().enumerate() {
                    keyed.push((x - 0.75 * le, l, 0, b + k));
                }
            }
        }
    }
    for k in &mut keyed {
        k.0 = k.0.rem_euclid(ring);
    }
    keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
    let mut free = vec![usize::MAX; total];
    let mut ndof = 0;
    for k in &keyed {
        if !constrained[k.3] {
            free[k.3] = ndof;
            ndof += 1;
        }
    }
    Ok((free, ndof))
}

/// An entry `(row, column, [m, c, k])` of the matrices on the free DOFs.
type Entry = (usize, usize, [f64; 3]);

/// The matrices' entries on the free DOFs as they are assembled: element blocks (beams and
/// continuous supports), then point terms (masses and discrete springs); and the load of the
/// settled ground.
struct Assembly<'a> {
    /// `free[full DOF]`: the free DOF, or `usize::MAX`.
    free: &'a [usize],
    blocks: Vec<Entry>,
    points: Vec<Entry>,
    /// The settlement load on the free DOFs, and whether any support has settled.
    load: Vec<f64>,
    settled: bool,
    /// `pile_row[full DOF]`: the rigid support whose removed DOF it is, or `usize::MAX`.
    pile_row: &'a [usize],
    /// The entries `(rigid support, free column, [m, c, k])` of the removed rows of the rigid supports.
    reactions: Vec<(usize, usize, [f64; 3])>,
}

impl Assembly<'_> {
    /// Adds `value c_i c_j` to matrix `which` for every pair of `(i, c_i)`, `(j, c_j)` of `dofs`.
    fn add_point(&mut self, dofs: &[(usize, f64)], which: MatrixKind, value: f64) {
        for &(i, ci) in dofs {
            for &(j, cj) in dofs {
                let (fi, fj) = (self.free[i], self.free[j]);
                let mut v = [0.0; 3];
                v[which.index()] = value * ci * cj;
                if fi != usize::MAX && fj != usize::MAX {
                    self.points.push((fi, fj, v));
                } else if fj != usize::MAX && self.pile_row[i] != usize::MAX {
                    self.reactions.push((self.pile_row[i], fj, v));
                }
            }
        }
    }

    /// Adds `sign block` to matrix `which` on rows `rows` and columns `cols`.
    fn add_block(&mut self, rows: &[usize], cols: &[usize], block: &[[f64; 4]; 4], which: MatrixKind, sign: f64) {
        for (a, &i) in rows.iter().enumerate() {
            for (b, &j) in cols.iter().enumerate() {
                let (fi, fj) = (self.free[i], self.free[j]);
                let mut v = [0.0; 3];
                v[which.index()] = sign * block[a][b];
                if fi != usize::MAX && fj != usize::MAX {
                    self.blocks.push((fi, fj, v));
                } else if fj != usize::MAX && self.pile_row[i] != usize::MAX {
                    self.reactions.push((self.pile_row[i], fj, v));
                }
            }
        }
    }

    /// Adds the load `coefficient * value` on every free DOF `(i, coefficient)` of `dofs`.
    fn add_load(&mut self, dofs: &[(usize, f64)], value: f64) {
        self.settled = true;
        for &(i, c) in dofs {
            if self.free[i] != usize::MAX {
                self.load[self.free[i]] += c * value;
            }
        }
    }

    /// The matrices of all the entries (duplicates summed).
    fn into_matrices(self, ndof: usize) -> MassDampingStiffness {
        let mut all = self.blocks;
        all.extend(self.points);
        MassDampingStiffness::from_entries(ndof, all)
    }
}

/// Layers: beam elements (of their extent, each of its section) and lumped masses.
fn add_layers(d: &TrackDescription, numbering: &Numbering, assembly: &mut Assembly<'_>) -> Result<()> {
    let n = d.elements;
    let le = d.element_length_m();
    let ring = d.ring_length_m;
    for (l, layer) in d.layers.iter().enumerate() {
        match layer {
            Layer::Beam { extent, sections, .. } => {
                let uniform = layer.element().expect("a beam layer");
                let (k, m) = (uniform.stiffness(le), uniform.mass(le));
                for e in (0..n).filter(|&e| extent.holds_element(e, le, ring)) {
                    let dofs = numbering.element_dofs(l, e);
                    if sections.is_empty() {
                        assembly.add_block(&dofs, &dofs, &k, MatrixKind::Stiffness, 1.0);
                        assembly.add_block(&dofs, &dofs, &m, MatrixKind::Mass, 1.0);
                    } else {
                        let element = layer.element_at(e, le).expect("a beam layer");
                        assembly.add_block(&dofs, &dofs, &element.stiffness(le), MatrixKind::Stiffness, 1.0);
                        assembly.add_block(&dofs, &dofs, &element.mass(le), MatrixKind::Mass, 1.0);
                    }
                }
            }
            Layer::Masses { mass_kg, .. } => {
                for k in 0..numbering.mass_positions[l].len() {
                    assembly.add_point(&[(numbering.base[l] + k, 1.0)], MatrixKind::Mass, *mass_kg);
                }
            }
        }
    }
    Ok(())
}

/// Supports: continuous and discrete springs and dampers (rigid ones removed DOFs), with the
/// load of their settled ground ends; returns the probes of the discrete and continuous supports
/// that [`SupportKind`] names.
fn add_supports(
    d: &TrackDescription,
    numbering: &Numbering,
    assembly: &mut Assembly<'_>,
) -> Result<(Vec<probes::DiscreteProbe>, Vec<probes::ContinuousProbe>)> {
    let (mut discrete, mut continuous) = (Vec::new(), Vec::new());
    for (si, s) in d.supports.iter().enumerate() {
        let key = format!("track.supports[{si}]");
        match s {
            Support::Continuous { name, upper, lower, stiffness_n_m2, damping_ns_m2, extent, scale, settlement } => {
                add_continuous_support(d, numbering, assembly, s, &key)?;
                if let Some(kind) = SupportKind::from_name(name) {
                    continuous.push(probes::ContinuousProbe {
                        kind,
                        upper: *upper,
                        lower: *lower,
                        stiffness_n_m2: *stiffness_n_m2,
                        damping_ns_m2: *damping_ns_m2,
                        extent: *extent,
                        scale: scale.clone(),
                        settlement: if lower.is_none() { settlement.clone() } else { Profile::default() },
                    });
                }
            }
            Support::Discrete { .. } => {
                let probe = add_discrete_support(d, numbering, assembly, s, &key)?;
                discrete.extend(probe);
            }
            Support::Rigid { .. } => {}
        }
    }
    Ok((discrete, continuous))
}

/// A discrete support's springs and dampers, each scaled by the support's scale at its position,
/// with the load of its settled ground end; returns its probe if [`SupportKind`] names it.
fn add_discrete_support(
    d: &TrackDescription,
    numbering: &Numbering,
    assembly: &mut Assembly<'_>,
    s: &Support,
    key: &str,
) -> Result<Option<probes::DiscreteProbe>> {
    let Support::Discrete {
        name,
        upper,
        lower,
        stiffness_n_m,
        damping_ns_m,
        spacing_m,
        offset_m,
        extent,
        scale,
        settlement,
    } = s
    else {
        unreachable!("a discrete support")
    };
    let ring = d.ring_length_m;
    let positions = points_on(extent, *spacing_m, *offset_m, ring, key)?;
    let kind = SupportKind::from_name(name);
    let bearing_area_m2 = match upper {
        Attachment::Mass(l) => match d.layers.get(*l) {
            Some(Layer::Masses { bearing_area_m2, .. }) => *bearing_area_m2,
            _ => 0.0,
        },
        _ => 0.0,
    };
    let mut probe = kind.map(|kind| probes::DiscreteProbe {
        kind,
        bearing_area_m2,
        on_rail: bending::on_rail(s),
        points: point_set(d, extent, *spacing_m, *offset_m, positions.len(), Some(*upper)),
        upper: Vec::with_capacity(positions.len()),
        lower: Vec::with_capacity(positions.len()),
        stiffness: Vec::with_capacity(positions.len()),
        damping: Vec::with_capacity(positions.len()),
        settlement: Vec::with_capacity(positions.len()),
    });
    for (k, x) in positions.iter().enumerate() {
        let x = x.rem_euclid(ring);
        let factor = scale.at(x, 1.0);
        let (stiffness, damping) = (stiffness_n_m * factor, damping_ns_m * factor);
        let mut dofs = attachment_dofs(d, numbering, *upper, k, s, x, key)?;
        let lower_dofs = attachment_dofs(d, numbering, *lower, k, s, x, key)?;
        let upper_count = dofs.len();
        dofs.extend(lower_dofs.into_iter().map(|(i, c)| (i, -c)));
        assembly.add_point(&dofs, MatrixKind::Stiffness, stiffness);
        assembly.add_point(&dofs, MatrixKind::Damping, damping);
        let settled = if *lower == Attachment::Ground { settlement.at(x, 0.0) } else { 0.0 };
        if settled != 0.0 {
            assembly.add_load(&dofs, stiffness * settled);
        }
        if let Some(p) = &mut probe {
            let free = |t: &[(usize, f64)], sign: f64| -> Vec<(usize, f64)> {
                t.iter()
                    .filter(|(i, _)| assembly.free[*i] != usize::MAX)
                    .map(|&(i, c)| (assembly.free[i], sign * c))
                    .collect()
            };
            p.upper.push(free(&dofs[..upper_count], 1.0));
            p.lower.push(free(&dofs[upper_count..], -1.0));
            p.stiffness.push(stiffness);
            p.damping.push(damping);
            p.settlement.push(settled);
        }
    }
    Ok(probe)
}

/// The element `node` and its local coordinate `xi` of a support at `s` element lengths round
/// a ring of `n` elements. A support within [`SUPPORT_ON_NODE_TOLERANCE`] of a node stands on it:
/// `offset + k spacing` rounded a little off a node would otherwise couple it to the node's
/// rotation and to the next node by shape functions of about 1e-10, a rounding residue that
/// differs from sleeper to sleeper and would break the repeating unit of the track's matrices
/// (`linalg::ring_product`).
fn support_node(s: f64, n: usize) -> (usize, f64) {
    let nearest = s.round();
    if (s - nearest).abs() <= SUPPORT_ON_NODE_TOLERANCE {
        return ((nearest as usize) % n, 0.0);
    }
    let node = (s.floor() as usize).min(n - 1);
    (node, s - node as f64)
}

/// How close to a node, in element lengths, a discrete support stands on it.
const SUPPORT_ON_NODE_TOLERANCE: f64 = 1e-9;

/// The points `offset + k spacing` of a support over `extent` as a probe's point set; a wheel is
/// over them where the layer `upper` (a masses layer or a beam under the rail) exists, or, for a
/// support on the rail, where the support does.
fn point_set(
    d: &TrackDescription,
    extent: &Extent,
    spacing: f64,
    offset: f64,
    count: usize,
    upper: Option<Attachment>,
) -> probes::PointSet {
    let presence = match upper {
        Some(Attachment::Mass(l)) | Some(Attachment::Beam(l)) if l > 0 => d.layers[l].extent(),
        _ => *extent,
    };
    let first = match *extent {
        Extent::Ring => offset,
        Extent::Span { start_m, .. } => start_m + offset,
    };
    probes::PointSet { first_m: first, spacing_m: spacing, count, ring: *extent == Extent::Ring, presence }
}

/// The probes of the rigid supports and, for every full DOF, the rigid support whose removed DOF
/// it is (`usize::MAX`: none).
fn rigid_probes(d: &TrackDescription, numbering: &Numbering) -> Result<(Vec<probes::RigidProbe>, Vec<usize>)> {
    let le = d.element_length_m();
    let mut pile_row = vec![usize::MAX; numbering.total];
    let mut rigid = Vec::new();
    let mut id = 0;
    // the piles of a slab; another rigid support (an approach slab's hinge) is no pile
    let is_pile = |layer: usize| matches!(&d.layers[layer], Layer::Beam { name, .. } if name == "slab");
    for s in &d.supports {
        if let Support::Rigid { layer, spacing_m, offset_m, extent } = s {
            if !is_pile(*layer) {
                continue;
            }
            let positions = points_on(extent, *spacing_m, *offset_m, d.ring_length_m, "track.supports.spacing_m")?;
            let points = point_set(d, extent, *spacing_m, *offset_m, positions.len(), Some(Attachment::Beam(*layer)));
            rigid.push(probes::RigidProbe { points, first_id: id });
            for x in positions {
                // on a mesh node: removed_dofs has checked it
                let node = (x.rem_euclid(d.ring_length_m) / le).round() as usize % d.elements;
                pile_row[numbering.base[*layer] + 2 * node] = id;
                id += 1;
            }
        }
    }
    Ok((rigid, pile_row))
}

/// The number of rigid supports of `pile_row`.
fn rigid_count(pile_row: &[usize]) -> usize {
    pile_row.iter().filter(|&&i| i != usize::MAX).count()
}

/// The entries `(rigid support, column, value)` as rows `entries[start[id]..start[id + 1]]`,
/// duplicates summed.
fn reaction_rows(mut reactions: Vec<(usize, usize, [f64; 3])>, count: usize) -> (Vec<usize>, Vec<(usize, [f64; 3])>) {
    reactions.sort_by_key(|&(id, j, _)| (id, j));
    let mut start = vec![0; count + 1];
    let mut entries: Vec<(usize, [f64; 3])> = Vec::with_capacity(reactions.len());
    let mut last = (usize::MAX, usize::MAX);
    for (id, j, v) in reactions {
        if (id, j) == last {
            let e = &mut entries.last_mut().expect("an entry").1;
            (0..3).for_each(|m| e[m] += v[m]);
        } else {
            entries.push((j, v));
            start[id + 1] = entries.len();
            last = (id, j);
        }
    }
    for id in 0..count {
        start[id + 1] = start[id + 1].max(start[id]);
    }
    (start, entries)
}

/// A continuous support (docs/model.md#layers-and-supports) between beam layers `upper` and
/// `lower` (None: the ground) on the elements of its extent, each scaled by the support's scale
/// at its midpoint; a settled ground loads the upper layer with `K_e s_e` (`s_e` the settlement
/// and its slope at the element's nodes).
fn add_continuous_support(
    d: &TrackDescription,
    numbering: &Numbering,
    assembly: &mut Assembly<'_>,
    support: &Support,
    key: &str,
) -> Result<()> {
    let Support::Continuous { upper, lower, stiffness_n_m2, damping_ns_m2, extent, scale, settlement, .. } = support
    else {
        unreachable!("a continuous support")
    };
    let (upper, lower) = (*upper, *lower);
    let le = d.element_length_m();
    let ring = d.ring_length_m;
    let beam_layer = |l: usize| matches!(d.layers.get(l), Some(Layer::Beam { .. }));
    if !beam_layer(upper) || lower.is_some_and(|l| !beam_layer(l)) {
        return Err(Error::invalid(key, "a continuous support joins beam layers"));
    }
    // `q integral(N_a^T N_b)` between the deflection shape functions of the two layers: the
    // Euler–Bernoulli consistent matrix when both are Euler beams.
    let blocks = |a: usize, b: usize, e: usize, [k, c]: [f64; 2]| -> [[[f64; 4]; 4]; 2] {
        let ea = d.layers[a].element_at(e, le).expect("a beam layer");
        let (pa, pb) = (ea.phi(le), d.layers[b].element_at(e, le).expect("a beam layer").phi(le));
        if pa == pb {
            [ea.foundation(k, le), ea.foundation(c, le)]
        } else {
            [k, c].map(|q| beam::cross_consistent(q, pa, pb, le))
        }
    };
    let sectioned = |l: usize| matches!(&d.layers[l], Layer::Beam { sections, .. } if !sections.is_empty());
    let per_element = !scale.is_empty() || sectioned(upper) || lower.is_some_and(sectioned);
    let values = [*stiffness_n_m2, *damping_ns_m2];
    let uniform = |a, b| blocks(a, b, 0, values);
    let (up_up, others) =
        (uniform(upper, upper), lower.map(|lo| (uniform(lo, lo), uniform(upper, lo), uniform(lo, upper))));
    for e in (0..d.elements).filter(|&e| extent.holds_element(e, le, ring)) {
        let local;
        let (up_up, others) = if per_element {
            let f = scale.at((e as f64 + 0.5) * le, 1.0);
            let q = [values[0] * f, values[1] * f];
            local = (
                blocks(upper, upper, e, q),
                lower.map(|lo| (blocks(lo, lo, e, q), blocks(upper, lo, e, q), blocks(lo, upper, e, q))),
            );
            (&local.0, &local.1)
        } else {
            (&up_up, &others)
        };
        let up = numbering.element_dofs(upper, e);
        for (m, which) in [MatrixKind::Stiffness, MatrixKind::Damping].into_iter().enumerate() {
            assembly.add_block(&up, &up, &up_up[m], which, 1.0);
            if let (Some(lo), Some((low_low, up_low, low_up))) = (lower, others) {
                let low = numbering.element_dofs(lo, e);
                assembly.add_block(&low, &low, &low_low[m], which, 1.0);
                assembly.add_block(&up, &low, &up_low[m], which, -1.0);
                assembly.add_block(&low, &up, &low_up[m], which, -1.0);
            }
        }
        if lower.is_none() && !settlement.is_empty() {
            let x0 = e as f64 * le;
            let h = 1e-3 * le;
            let slope = |x: f64| (settlement.at(x + h, 0.0) - settlement.at(x - h, 0.0)) / (2.0 * h);
            let s_e = [settlement.at(x0, 0.0), slope(x0), settlement.at(x0 + le, 0.0), slope(x0 + le)];
            if s_e.iter().any(|&v| v != 0.0) {
                for (a, &i) in up.iter().enumerate() {
                    let load: f64 = (0..4).map(|b| up_up[0][a][b] * s_e[b]).sum();
                    assembly.add_load(&[(i, 1.0)], load);
                }
            }
        }
    }
    Ok(())
}

/// The positions of `extent` (docs: [`Extent::points`]), or an error naming `key`.
fn points_on(extent: &Extent, spacing: f64, offset: f64, ring: f64, key: &str) -> Result<Vec<f64>> {
    extent.points(spacing, offset, ring).ok_or_else(|| match extent {
        Extent::Ring => Error::invalid(key, format!("spacing {spacing} m must divide the ring length {ring} m")),
        Extent::Span { start_m, end_m } => Error::invalid(
            key,
            format!("no position {offset} m + k x {spacing} m from {start_m} m lies before {end_m} m"),
        ),
    })
}

/// The DOFs and coefficients of attachment `a` of discrete support `support` at its `k`-th
/// position `x`.
fn attachment_dofs(
    d: &TrackDescription,
    numbering: &Numbering,
    a: Attachment,
    k: usize,
    support: &Support,
    x: f64,
    key: &str,
) -> Result<Vec<(usize, f64)>> {
    let Support::Discrete { spacing_m: spacing, offset_m: offset, extent, .. } = support else {
        unreachable!("a discrete support")
    };
    let n = d.elements;
    let le = d.element_length_m();
    Ok(match a {
        Attachment::Ground => Vec::new(),
        Attachment::Beam(l) => {
            if !matches!(d.layers.get(l), Some(Layer::Beam { .. })) {
                return Err(Error::invalid(key, format!("layer {l} is not a beam")));
            }
            let (node, xi) = support_node(x / le, n);
            let shape = d.beam_shape_functions(l, node, xi);
            let b = numbering.base[l];
            let next = (node + 1) % n;
            let dofs = [b + 2 * node, b + 2 * node + 1, b + 2 * next, b + 2 * next + 1];
            dofs.into_iter().zip(shape).filter(|(_, c)| c.abs() > 1e-14).collect()
        }
        Attachment::Mass(l) => match d.layers.get(l) {
            Some(Layer::Masses { spacing_m, offset_m, extent: layer_extent, .. })
                if (spacing_m - spacing).abs() < 1e-12
                    && (offset_m - offset).abs() < 1e-12
                    && layer_extent == extent =>
            {
                vec![(numbering.base[l] + k, 1.0)]
            }
            // a support over part of a span of masses: the mass at the support's position
            Some(Layer::Masses { .. }) => {
                let tol = 1e-9 * d.ring_length_m;
                let found =
                    numbering.mass_positions[l].iter().position(|p| (p.rem_euclid(d.ring_length_m) - x).abs() < tol);
                match found {
                    Some(m) => vec![(numbering.base[l] + m, 1.0)],
                    None => return Err(Error::invalid(key, format!("layer {l} has no mass at {x} m"))),
                }
            }
            _ => return Err(Error::invalid(key, format!("layer {l} is not a masses layer"))),
        },
    })
}
