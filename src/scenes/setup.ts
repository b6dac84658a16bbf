import { fillShapes, latticeCount, shapeVolume } from '../physics/fill.ts';
import type { SphParameters } from '../physics/parameters.ts';
import { schemaDefaults, type ParamValues } from '../params/schema.ts';
import { SCENES } from './catalog.ts';
import type { SceneDescriptor, SceneId } from './types.ts';

/** The parameter values a scene starts with: the schema's defaults with the scene's own on top. */
export function sceneDefaults(id: SceneId): ParamValues {
  return { ...schemaDefaults(), ...SCENES[id].defaults, scene: id };
}

/**
 * Lattice spacing that fills the scene's fluid with as close to `particles` particles as the
 * lattice allows: starts from s = (V/N)^(1/3) and bisects on the actual lattice count (whole layers
 * per axis make the count a step function of s, so it is the nearest step, not exactly N).
 */
export function spacingFor(scene: SceneDescriptor, particles: number): number {
  const volume = scene.fluid.reduce((sum, shape) => sum + shapeVolume(shape), 0);
  const guess = Math.cbrt(volume / particles);
  let lo = guess * 0.8; // dense: more particles than asked
  let hi = guess * 1.25; // sparse: fewer
  let best = guess;
  let bestError = Math.abs(latticeCount(scene.fluid, guess) - particles);
  for (let iteration = 0; iteration < 30; iteration++) {
    const mid = 0.5 * (lo + hi);
    const count = latticeCount(scene.fluid, mid);
    const error = Math.abs(count - particles);
    if (error < bestError) {
      best = mid;
      bestError = error;
    }
    if (count > particles) lo = mid;
    else hi = mid;
  }
  return best;
}

/** The physical parameters of a scene at the given control values. */
export function sphParameters(scene: SceneDescriptor, v: ParamValues): SphParameters {
  const spacing = spacingFor(scene, v.particles);
  return {
    smoothingRadius: v.h * spacing,
    particleSpacing: spacing,
    restDensity: v.density,
    stiffness: v.k,
    restPressure: v.p0,
    clampNegativePressure: v.clamp,
    viscosity: v.viscosity,
    artificialViscosity: v.av,
    gravity: [0, -v.gravity, 0],
    timeStep: v.dt,
    wallRestitution: v.restitution,
    wallModel: v.walls,
    timeStepping: v.adaptive ? 'adaptive' : 'fixed',
    domain: scene.domain,
    piston: scene.piston,
  };
}

export interface SceneSetup {
  readonly scene: SceneDescriptor;
  readonly params: SphParameters;
  readonly positions: Float32Array;
  /** The count asked for; the lattice gives `positions.length / 3`, which is usually a little different. */
  readonly requestedParticles: number;
}

export function buildScene(id: SceneId, v: ParamValues): SceneSetup {
  const scene = SCENES[id];
  const params = sphParameters(scene, v);
  return { scene, params, positions: fillShapes(scene.fluid, params.particleSpacing, v.seed), requestedParticles: v.particles };
}
