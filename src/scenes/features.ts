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
    curvatureFlow: rendering && v.iterations > 0 && FLOW_VIEWS.has(v.view),
    thickness: rendering && ((v.view === 'final' && v.absorption > 0) || v.view === 'thickness'),
    timestamps: v.stats,
  };
}
