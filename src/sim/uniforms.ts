import { reflectStruct, type StructLayout } from '../gpu/struct-layout.ts';
import { PAIR_TERM_PARAMS, pairTermsWgsl } from './pair-terms.ts';
import commonWgsl from '../../shaders/common.wgsl?raw';
import inspectionWgsl from '../../shaders/inspection.wgsl?raw';
import dfsphCommonWgsl from '../../shaders/dfsph-common.wgsl?raw';
import pbfCommonWgsl from '../../shaders/pbf-common.wgsl?raw';
import ghostWallsWgsl from '../../shaders/ghost-walls.wgsl?raw';
import prefixSumWgsl from '../../shaders/prefix-sum.wgsl?raw';
import bitonicSortWgsl from '../../shaders/bitonic-sort.wgsl?raw';
import bodyShapesWgsl from '../../shaders/body-shapes.wgsl?raw';
import { pbfConstants } from '../physics/pbf.ts';
import { MAX_BODIES } from '../physics/bodies.ts';
import { DECOMPRESSION_RATE } from '../physics/decompression.ts';
import { dfsphSettings, pbfSettings, wallInset, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { kinematicViscosity, soundSpeed } from '../physics/timestep.ts';
import { CHEBYSHEV_RESTART, CHEBYSHEV_RHO, CHEBYSHEV_RHO_LATE, DIVERGENCE_DENSE_RATIO, jacobiNeighbourBound, JACOBI_RELAXATION, SURFACE_DENSITY_RATIO, WARM_START_FRACTION } from '../physics/dfsph.ts';
import type { WallTable } from '../physics/walls.ts';
import type { GridSpec } from '../physics/grid.ts';

/** Host layout of `struct SimParams` in shaders/common.wgsl. */
export const SIM_PARAMS = reflectStruct(commonWgsl, 'SimParams');
/** Host layout of `struct StepState` in shaders/common.wgsl (a storage buffer the host reads back). */
export const STEP_STATE = reflectStruct(commonWgsl, 'StepState');
/** Host layout of `struct Inspection` in shaders/inspection.wgsl (the host writes `id` and reads the rest back). */
export const INSPECTION = reflectStruct(inspectionWgsl, 'Inspection');
/** Host layout of `struct DfsphParams` in shaders/dfsph-common.wgsl (DFSPH scenes only). */
export const DFSPH_PARAMS = reflectStruct(dfsphCommonWgsl, 'DfsphParams');
/** Host layout of `struct PbfParams` in shaders/pbf-common.wgsl. */
export const PBF_PARAMS = reflectStruct(pbfCommonWgsl, 'PbfParams');
/** Host layout of `struct WallTable` in shaders/ghost-walls.wgsl. */
export const WALL_TABLE = reflectStruct(ghostWallsWgsl, 'WallTable');
/** Host layout of `struct ScanLevel` in shaders/prefix-sum.wgsl. */
export const SCAN_LEVEL = reflectStruct(prefixSumWgsl, 'ScanLevel');
/** Host layout of `struct BitonicStage` in shaders/bitonic-sort.wgsl. */
export const BITONIC_STAGE = reflectStruct(bitonicSortWgsl, 'BitonicStage');
/** Host layout of `struct Body` in shaders/body-shapes.wgsl (the body table: a vec4u header, then MAX_BODIES of these). */
export const BODY = reflectStruct(bodyShapesWgsl, 'Body');
export const BODY_TABLE_BYTES = 16 + MAX_BODIES * BODY.size;

/**
 * The kernels' factors in terms of q = r/h, for float32: the paper's forms carry h⁹ and h⁶, which
 * for h of a few millimetres are ~1e-20 and ~1e-14 — representable, but the products run through
 * many decades. With q the factors are O(1/h³…1/h⁵) and every bracket is O(1).
 *   W_poly6(r)   = 315/(64π h⁹)(h² − r²)³ = [315/(64π h³)] (1 − q²)³
 *   ∇W_spiky(r⃗)  = −45/(π h⁶)(h − r)² r̂   = [−45/(π h⁴)] (1 − q)² r̂
 *   ∇²W_visc(r)  = 45/(π h⁶)(h − r)       = [45/(π h⁵)]  (1 − q)
 *   W_cubic(r)   = [8/(π h³)] w(q)  (DFSPH's kernel; the gradient's factor 6 · 8/(π h⁴) follows in WGSL)
 */
export function kernelsForGpu(h: number): { poly6Scaled: number; spikyGradScaled: number; viscLaplacianScaled: number; cubicScaled: number } {
  return {
    poly6Scaled: 315 / (64 * Math.PI * h ** 3),
    spikyGradScaled: -45 / (Math.PI * h ** 4),
    viscLaplacianScaled: 45 / (Math.PI * h ** 5),
    cubicScaled: 8 / (Math.PI * h ** 3),
  };
}

const FLOAT32_MAX = 3.4028234663852886e38;

/**
 * u32s per particle of the neighbour list the density pass writes for the force pass: a count,
 * room for 1.5× the particles within h of a lattice particle at rest ((4/3)π(h/s)³ + 1, itself
 * counted, though the list leaves it out) plus 8 (compression adds a few; a particle with more
 * falls back to the grid loop, correct but slower), and one spare slot the overflow writes into.
 */
export function neighbourStride(p: SphParameters): number {
  const expected = (4 / 3) * Math.PI * (p.smoothingRadius / p.particleSpacing) ** 3 + 1;
  return 2 + Math.min(254, Math.max(16, Math.ceil(1.5 * expected) + 8));
}

/** Neighbours a list of `stride` u32 holds: the count and one spare slot take two (shaders/density.wgsl). */
export function neighbourCapacity(stride: number): number {
  return stride - 2;
}

/** The ghost-wall table (src/physics/walls.ts) as WallTable. */
export function packWallTable(table: WallTable): ArrayBuffer {
  return WALL_TABLE.pack({
    range: [table.d0, 1 / (table.h - table.d0), 0, 0],
    density: table.density,
    force: table.force,
    quadrantDensity: table.quadrantDensity,
    quadrantForce: table.quadrantForce,
  });
}

/** The user's push on the fluid (see shaders/forces.wgsl); strength 0 when nobody pushes. */
export interface Interaction {
  readonly point: readonly [number, number, number];
  readonly velocity: readonly [number, number, number];
  /** Radius of influence [m]. */
  readonly radius: number;
  /** Rate [1/s] at which particles inside take on the cursor's velocity. */
  readonly strength: number;
}

export const NO_INTERACTION: Interaction = { point: [0, 0, 0], velocity: [0, 0, 0], radius: 1, strength: 0 };

export function packSimParams(
  p: SphParameters,
  c: DerivedConstants,
  grid: GridSpec,
  particleCount: number,
  interaction: Interaction = NO_INTERACTION,
  /** u32s per particle of the neighbour list buffer (count, slots, spare); neighbourStride(p) by default. */
  stride: number = neighbourStride(p),
): ArrayBuffer {
  const h = p.smoothingRadius;
  return SIM_PARAMS.pack({
    gridOrigin: grid.origin,
    cellSize: grid.cellSize,
    gridDims: grid.dims,
    cellCount: grid.cellCount,
    domainMin: p.domain.min,
    particleCount,
    domainMax: p.domain.max,
    h,
    gravity: p.gravity,
    h2: h * h,
    invH: 1 / h,
    mass: c.particleMass,
    restDensity: p.restDensity,
    stiffness: p.stiffness,
    restPressure: p.restPressure,
    maxDt: p.timeStep,
    restitution: p.wallRestitution,
    ...kernelsForGpu(h),
    minPressure: p.clampNegativePressure ? 0 : -FLOAT32_MAX,
    interactionPoint: interaction.point,
    interactionRadius: interaction.radius,
    interactionVelocity: interaction.velocity,
    interactionStrength: interaction.strength,
    pistonAmplitude: p.piston?.amplitude ?? 0,
    pistonOmega: p.piston ? (2 * Math.PI) / p.piston.period : 0,
    soundSpeed: soundSpeed(p),
    kinematicViscosity: kinematicViscosity(p),
    wallInset: wallInset(p),
    neighbourStride: stride,
  });
}

/**
 * DFSPH's uniforms: its tolerances, and the dispatch of one thread per particle as the host folds
 * it (dispatchThreads), which the convergence check writes as the solve loops' indirect arguments.
 */
export function packDfsphParams(
  p: SphParameters,
  particleCount: number,
  workgroupSize: number,
  maxPerDimension: number,
  /** Corrections encoded per step (divergence, density). */
  iterationLimit: readonly [number, number],
): ArrayBuffer {
  const groups = Math.ceil(particleCount / workgroupSize);
  const x = Math.min(groups, maxPerDimension);
  const settings = dfsphSettings(p);
  return DFSPH_PARAMS.pack({
    workgroups: [x, Math.ceil(groups / x)],
    iterationLimit,
    densityTolerance: settings.densityTolerance,
    divergenceTolerance: settings.divergenceTolerance,
    warmStartDensity: WARM_START_FRACTION.density,
    surfaceDensity: SURFACE_DENSITY_RATIO * p.restDensity,
    relaxation: JACOBI_RELAXATION,
    warmStartDivergence: WARM_START_FRACTION.divergence,
    chebyshevRho: CHEBYSHEV_RHO,
    chebyshevRhoLate: CHEBYSHEV_RHO_LATE,
    chebyshevRestart: CHEBYSHEV_RESTART,
    neighbourBound: jacobiNeighbourBound(p.smoothingRadius, p.particleSpacing),
    decompressionRate: DECOMPRESSION_RATE * p.restDensity,
    denseDensity: DIVERGENCE_DENSE_RATIO * p.restDensity,
  });
}

/** PBF's uniforms (src/physics/pbf.ts: ε and s_corr scaled by the rest lattice's denominator). */
export function packPbfParams(p: SphParameters, c: DerivedConstants): ArrayBuffer {
  const settings = pbfSettings(p);
  const constants = pbfConstants(settings, p.particleSpacing, p.smoothingRadius, c.particleMass, p.restDensity);
  return PBF_PARAMS.pack({ ...constants, xsph: settings.xsph, decompressionRate: DECOMPRESSION_RATE * p.restDensity, vorticity: settings.vorticity });
}

/** Every struct the host packs or decodes, with the shader file that declares it, or the generated source (checked by tests, as uniforms). */
export const SIM_UNIFORM_STRUCTS = [
  { layout: SIM_PARAMS, shader: 'common.wgsl' },
  { layout: SCAN_LEVEL, shader: 'prefix-sum.wgsl' },
  { layout: BITONIC_STAGE, shader: 'bitonic-sort.wgsl' },
  { layout: STEP_STATE, shader: 'common.wgsl' },
  { layout: WALL_TABLE, shader: 'ghost-walls.wgsl' },
  { layout: DFSPH_PARAMS, shader: 'dfsph-common.wgsl' },
  { layout: PBF_PARAMS, shader: 'pbf-common.wgsl' },
  { layout: INSPECTION, shader: 'inspection.wgsl' },
  { layout: BODY, shader: 'body-shapes.wgsl' },
  // Generated from the pair terms' descriptors: the source is the generated code, not a file.
  { layout: PAIR_TERM_PARAMS, shader: 'src/sim/pair-terms.ts', source: pairTermsWgsl() },
] as const satisfies readonly { layout: StructLayout; shader: string; source?: string }[];
