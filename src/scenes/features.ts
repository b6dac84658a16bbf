import type { ParamValues } from '../params/schema.ts';
import type { SceneDescriptor } from './types.ts';
import type { Solver } from '../physics/dfsph.ts';

/**
 * What a scene uses, from its descriptor and its parameter values: the simulation and the renderer
 * build only these (src/sim/features.ts and the renderer's pass list follow the same rules), and
 * the panel shows only the controls that act on them.
 */
export interface SceneFeatures {
  // simulation
  readonly solver: Solver;
  readonly viscosity: boolean;
  readonly artificialViscosity: boolean;
  readonly ghostWalls: boolean;
  readonly piston: boolean;
  readonly interaction: boolean;
  readonly adaptive: boolean;
  // rendering
  readonly rendering: boolean;
  readonly perParticleColor: boolean;
  readonly curvatureFlow: boolean;
  readonly narrowRange: boolean;
  /** The world the final view refracts (sky, floor, glass walls). */
  readonly environment: boolean;
  /** The water's shadow on the floor (its thickness seen from the light). */
  readonly shadow: boolean;
  /** Isolated and fast particles drawn as spray. */
  readonly spray: boolean;
  readonly thickness: boolean;
  readonly timestamps: boolean;
}

const FLOW_VIEWS = new Set(['final', 'smoothed-depth', 'normals']);

export function sceneFeatures(scene: SceneDescriptor, v: ParamValues, options: { rendering?: boolean } = {}): SceneFeatures {
  const rendering = options.rendering ?? true;
  return {
    solver: v.solver,
    viscosity: v.viscosity > 0,
    artificialViscosity: v.av > 0,
    ghostWalls: v.walls === 'ghost',
    piston: scene.piston !== undefined && scene.piston.amplitude > 0,
    interaction: scene.interaction && v.interaction,
    adaptive: v.adaptive,
    rendering,
    perParticleColor: rendering && v.color !== 'uniform' && (v.view === 'final' || v.view === 'spheres'),
    curvatureFlow: rendering && v.smoothing === 'curvature-flow' && v.iterations > 0 && FLOW_VIEWS.has(v.view),
    narrowRange: rendering && v.smoothing === 'narrow-range' && FLOW_VIEWS.has(v.view),
    thickness: rendering && (v.view === 'final' || v.view === 'thickness'),
    environment: rendering && v.view === 'final',
    shadow: rendering && v.view === 'final' && v.absorption > 0,
    spray: rendering && v.view === 'final' && v.spray,
    timestamps: v.stats,
  };
}
