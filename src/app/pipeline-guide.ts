import type { ColorMode } from '../render/settings.ts';
import { CFL_FACTOR, FORCE_FACTOR, VISCOUS_FACTOR } from '../physics/timestep.ts';

/** What one pass of the step does, as the pipeline mode shows it beside the pass. */
export interface PassGuide {
  /** The slides' stage, or the solver's. */
  readonly stage: string;
  /** What the pass computes, with its formula. */
  readonly text: string;
  /** The colour mode that shows what it wrote (null: the user's own). */
  readonly color: ColorMode | null;
  /** Whether the grid's voxel offsets are complete after it (the panel then shows their histogram). */
  readonly offsets?: boolean;
}

/**
 * The step's passes by label (the SimStage labels of src/sim/passes), in the terms of the seed
 * slides' pipeline (Harada et al. 2007: 1.0 grid insert, 1.1 sort, 1.2 index, 2.0 density, 3.0
 * forces) and of DFSPH (Bender & Koschier 2015).
 */
export const PASS_GUIDE: Readonly<Record<string, PassGuide>> = {
  'grid-insert': {
    stage: '1.0 Grid insert',
    text: 'Each particle gets the key of its voxel, k = x + nx (y + ny z), voxels of h/2 from the tank\'s corner, and is counted in it (atomicAdd). Colour: the voxel.',
    color: 'voxel',
  },
  'prefix-sum': {
    stage: '1.1 Grid sort (counting)',
    text: 'An exclusive prefix sum of the voxel counts: each voxel\'s first slot in the sorted order — the voxel offsets.',
    color: 'voxel',
    offsets: true,
  },
  'counting-scatter': {
    stage: '1.1 Grid sort (counting)',
    text: 'Each particle\'s slot: its voxel\'s offset plus its rank in the voxel (stable: by id). The sort is now known; the reorder applies it.',
    color: 'voxel',
    offsets: true,
  },
  'bitonic-sort': {
    stage: '1.1 Grid sort (bitonic)',
    text: 'As in the slides: a bitonic merge sort of the (key, index) pairs, log₂N (log₂N + 1)/2 compare-and-swap stages over the padded list.',
    color: 'voxel',
  },
  'grid-index': {
    stage: '1.2 Grid index',
    text: 'Each voxel\'s first sorted slot: where the sorted keys step past it (slot-step), or by a binary search per voxel as in the slides (index=binary-search).',
    color: 'voxel',
    offsets: true,
  },
  reorder: {
    stage: 'Reorder',
    text: 'The state copied into the sorted order, so that each voxel\'s particles lie together in memory. Colour: the slot, 0 → N − 1.',
    color: 'sorted',
  },
  density: {
    stage: '2.0 Density',
    text: 'ρ_i = Σ_j m W(r_ij, h) over the voxels within h (poly6, Müller et al. 2003), the walls\' ghosts added; p_i = p0 + k (ρ_i − ρ0). Each particle\'s neighbour list is written too. Colour: ρ/ρ0 − 1.',
    color: 'density',
  },
  forces: {
    stage: '3.0 Force update',
    text: 'a_i = −Σ_j m (p_i + p_j)/(2 ρ_i ρ_j) ∇W_spiky + μ Σ_j m (v_j − v_i)/(ρ_i ρ_j) ∇²W_visc + g; then v += a dt, x += v dt, and the walls. Colour: |a|.',
    color: 'acceleration',
  },
  timestep: {
    stage: 'Time step',
    text: `t += dt; with the adaptive step, the next dt = min(${CFL_FACTOR} h/(√k + |v|max), ${VISCOUS_FACTOR} h²/ν, ${FORCE_FACTOR} √(h/|a|max)) from max-reductions on the GPU. The step is complete.`,
    color: null,
  },
  'dfsph factor': {
    stage: 'DFSPH: factor',
    text: 'α_i = ρ_i / (|Σ_j m ∇W_ij|² + Σ_j |m ∇W_ij|²), the diagonal of each particle\'s pressure solve (Bender & Koschier 2015); the same loop starts both solves from the last step\'s pressure (the warm start) and applies the divergence solve\'s. Colour: ρ/ρ0 − 1.',
    color: 'density',
  },
  'divergence solve': {
    stage: 'DFSPH: divergence solve',
    text: 'Jacobi corrections of the velocity until Dρ/Dt, the density\'s rate of change, averages below η_v: a divergence-free velocity field. Colour: the speed.',
    color: 'speed',
  },
  'non-pressure forces': {
    stage: 'DFSPH: non-pressure forces',
    text: 'Viscosity, artificial viscosity, gravity and the push: the predicted velocity v* = v + a dt. Colour: their |a|.',
    color: 'acceleration',
  },
  'density solve': {
    stage: 'DFSPH: density solve',
    text: 'Jacobi corrections of v* until the density it predicts, ρ + dt Dρ/Dt, is within η of ρ0. Colour: the speed.',
    color: 'speed',
  },
  'dfsph integrate': {
    stage: 'DFSPH: integrate',
    text: 'x += v dt, and the walls. Colour: the speed.',
    color: 'speed',
  },
};
