/**
 * WGSL sources of the simulation passes. WGSL has no #include: each pass is compiled as
 * dispatch.wgsl, then common.wgsl (the SPH passes, which bind SimParams), then its own file.
 */
import dispatch from '../../shaders/dispatch.wgsl?raw';
import common from '../../shaders/common.wgsl?raw';
import gridInsert from '../../shaders/grid-insert.wgsl?raw';
import bitonicKeys from '../../shaders/bitonic-keys.wgsl?raw';
import prefixSum from '../../shaders/prefix-sum.wgsl?raw';
import countingScatter from '../../shaders/counting-scatter.wgsl?raw';
import bitonicSort from '../../shaders/bitonic-sort.wgsl?raw';
import gridIndex from '../../shaders/grid-index.wgsl?raw';
import reorder from '../../shaders/reorder.wgsl?raw';
import density from '../../shaders/density.wgsl?raw';
import forces from '../../shaders/forces.wgsl?raw';
import timestep from '../../shaders/timestep.wgsl?raw';
import ghostWalls from '../../shaders/ghost-walls.wgsl?raw';
import ghostWallsOff from '../../shaders/ghost-walls-off.wgsl?raw';
import neighbourRows from '../../shaders/neighbour-rows.wgsl?raw';
import stats from '../../shaders/stats.wgsl?raw';

const PASS_SOURCES = {
  'grid-insert': gridInsert,
  'bitonic-keys': bitonicKeys,
  'prefix-sum': prefixSum,
  'counting-scatter': countingScatter,
  'bitonic-sort': bitonicSort,
  'grid-index': gridIndex,
  reorder,
  density,
  forces,
  timestep,
  stats,
} as const;

export type SimShaderName = keyof typeof PASS_SOURCES;

/** Passes that do not bind SimParams, and so compile without common.wgsl. */
const GENERIC: ReadonlySet<SimShaderName> = new Set(['prefix-sum', 'bitonic-sort']);

/** The neighbour loops: they include the row ranges and the ghost-wall terms (or the terms' stub). */
const NEIGHBOUR_LOOPS: ReadonlySet<SimShaderName> = new Set(['density', 'forces']);

export function simShaderSource(name: SimShaderName, options: { ghostWalls?: boolean } = {}): string {
  const walls = options.ghostWalls ? ghostWalls : ghostWallsOff;
  const parts = GENERIC.has(name) ? [dispatch] : NEIGHBOUR_LOOPS.has(name) ? [dispatch, common, neighbourRows, walls] : [dispatch, common];
  return `${parts.join('\n')}\n// ---- ${name}.wgsl ----\n${PASS_SOURCES[name]}`;
}
