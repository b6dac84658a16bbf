/**
 * WGSL sources of the simulation passes. WGSL has no #include: each pass is compiled as
 * dispatch.wgsl, then common.wgsl (the SPH passes, which bind SimParams), then its own file; the
 * force terms come with the pair terms' code (src/sim/pair-terms.ts).
 */
import dispatch from '../../shaders/dispatch.wgsl?raw';
import common from '../../shaders/common.wgsl?raw';
import kernelShapes from '../../shaders/kernel-shapes.wgsl?raw';
import gridInsert from '../../shaders/grid-insert.wgsl?raw';
import bitonicKeys from '../../shaders/bitonic-keys.wgsl?raw';
import prefixSum from '../../shaders/prefix-sum.wgsl?raw';
import countingScatter from '../../shaders/counting-scatter.wgsl?raw';
import bitonicSort from '../../shaders/bitonic-sort.wgsl?raw';
import gridIndex from '../../shaders/grid-index.wgsl?raw';
import reorder from '../../shaders/reorder.wgsl?raw';
import density from '../../shaders/density.wgsl?raw';
import forces from '../../shaders/forces.wgsl?raw';
import forceTerms from '../../shaders/force-terms.wgsl?raw';
import inspect from '../../shaders/inspect.wgsl?raw';
import inspection from '../../shaders/inspection.wgsl?raw';
import timestep from '../../shaders/timestep.wgsl?raw';
import ghostWalls from '../../shaders/ghost-walls.wgsl?raw';
import ghostWallsOff from '../../shaders/ghost-walls-off.wgsl?raw';
import neighbourRows from '../../shaders/neighbour-rows.wgsl?raw';
import stats from '../../shaders/stats.wgsl?raw';
import neighbourVisit from '../../shaders/neighbour-visit.wgsl?raw';
import wallContact from '../../shaders/wall-contact.wgsl?raw';
import dfsphCommon from '../../shaders/dfsph-common.wgsl?raw';
import dfsphFactor from '../../shaders/dfsph-factor.wgsl?raw';
import dfsphError from '../../shaders/dfsph-error.wgsl?raw';
import dfsphCheck from '../../shaders/dfsph-check.wgsl?raw';
import dfsphApply from '../../shaders/dfsph-apply.wgsl?raw';
import dfsphIntegrate from '../../shaders/dfsph-integrate.wgsl?raw';
import pbfCommon from '../../shaders/pbf-common.wgsl?raw';
import pbfPredict from '../../shaders/pbf-predict.wgsl?raw';
import pbfLambda from '../../shaders/pbf-lambda.wgsl?raw';
import pbfCorrect from '../../shaders/pbf-correct.wgsl?raw';
import pbfVelocity from '../../shaders/pbf-velocity.wgsl?raw';
import pbfVorticity from '../../shaders/pbf-vorticity.wgsl?raw';
import bodies from '../../shaders/bodies.wgsl?raw';
import bodyShapes from '../../shaders/body-shapes.wgsl?raw';
import bodyLoop from '../../shaders/body-loop.wgsl?raw';
import bodyLoopOff from '../../shaders/body-loop-off.wgsl?raw';
import bodyContact from '../../shaders/body-contact.wgsl?raw';
import bodyContactOff from '../../shaders/body-contact-off.wgsl?raw';
import bodyForces from '../../shaders/body-forces.wgsl?raw';
import bodyIntegrate from '../../shaders/body-integrate.wgsl?raw';
import { pairTermsWgsl } from './pair-terms.ts';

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
  inspect,
  timestep,
  stats,
  'dfsph-factor': dfsphFactor,
  'dfsph-error': dfsphError,
  'dfsph-check': dfsphCheck,
  'dfsph-apply': dfsphApply,
  'dfsph-integrate': dfsphIntegrate,
  'pbf-predict': pbfPredict,
  'pbf-lambda': pbfLambda,
  'pbf-correct': pbfCorrect,
  'pbf-velocity': pbfVelocity,
  'pbf-vorticity': pbfVorticity,
  'body-forces': bodyForces,
  'body-integrate': bodyIntegrate,
} as const;

export type SimShaderName = keyof typeof PASS_SOURCES;
/** Every simulation pass's shader. */
export const SIM_SHADER_NAMES = Object.keys(PASS_SOURCES) as SimShaderName[];

/**
 * The shared parts a pass is compiled after, in order; 'walls' is the ghost-wall terms or their
 * stub, 'body-loop' the bodies' boundary neighbours or its stub. Every pass with 'wall-contact' also
 * gets the bodies' contact (or its stub), and the body table comes with either where bodies are on.
 */
type Part = 'common' | 'neighbour-rows' | 'walls' | 'neighbour-visit' | 'force-terms' | 'wall-contact' | 'dfsph-common' | 'pbf-common' | 'inspection' | 'body-loop' | 'body-table';

const NEIGHBOUR_LOOP: readonly Part[] = ['common', 'neighbour-rows', 'walls'];
const DFSPH_LOOP: readonly Part[] = [...NEIGHBOUR_LOOP, 'dfsph-common', 'neighbour-visit', 'body-loop'];
const PBF_LOOP: readonly Part[] = [...NEIGHBOUR_LOOP, 'pbf-common', 'neighbour-visit'];

/** Passes not listed compile after common.wgsl alone. */
const PARTS: Partial<Record<SimShaderName, readonly Part[]>> = {
  // These do not bind SimParams.
  'prefix-sum': [],
  'bitonic-sort': [],
  density: [...NEIGHBOUR_LOOP, 'body-loop'],
  forces: [...NEIGHBOUR_LOOP, 'neighbour-visit', 'force-terms', 'body-loop', 'wall-contact'],
  inspect: [...NEIGHBOUR_LOOP, 'neighbour-visit', 'force-terms', 'body-loop', 'inspection'],
  'dfsph-factor': DFSPH_LOOP,
  'dfsph-error': [...DFSPH_LOOP, 'wall-contact'],
  'dfsph-apply': DFSPH_LOOP,
  'dfsph-check': ['common', 'dfsph-common'],
  'dfsph-integrate': ['common', 'wall-contact'],
  'pbf-lambda': [...PBF_LOOP, 'body-loop'],
  'pbf-correct': [...PBF_LOOP, 'body-loop', 'wall-contact'],
  'pbf-velocity': PBF_LOOP,
  'pbf-vorticity': PBF_LOOP,
  'body-forces': ['common', 'neighbour-rows', 'body-table'],
  'body-integrate': ['common', 'body-table'],
};

export function simShaderSource(name: SimShaderName, options: { ghostWalls?: boolean; bodies?: boolean } = {}): string {
  const on = options.bodies ?? false;
  const sources: Record<Part, string> = {
    common: `${common}\n${kernelShapes}`,
    'neighbour-rows': neighbourRows,
    walls: options.ghostWalls ? ghostWalls : ghostWallsOff,
    'neighbour-visit': neighbourVisit,
    'force-terms': `${pairTermsWgsl()}\n${forceTerms}`,
    'wall-contact': `${wallContact}\n${on ? bodyContact : bodyContactOff}`,
    'body-loop': on ? bodyLoop : bodyLoopOff,
    'body-table': `${bodyShapes}\n${bodies}`,
    'dfsph-common': dfsphCommon,
    'pbf-common': pbfCommon,
    inspection,
  };
  const listed = PARTS[name] ?? ['common'];
  const needsTable = on && listed.some((part) => part === 'body-loop' || part === 'wall-contact') && !listed.includes('body-table');
  const parts = [dispatch, ...(needsTable ? [...listed, 'body-table' as const] : listed).map((part) => sources[part])];
  return `${parts.join('\n')}\n// ---- ${name}.wgsl ----\n${PASS_SOURCES[name]}`;
}
