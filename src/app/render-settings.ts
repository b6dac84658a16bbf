import type { ParamValues } from '../params/schema.ts';
import type { RenderSettings } from '../render/renderer.ts';
import type { ColorMode } from '../render/passes/spheres.ts';
import type { SceneSetup } from '../scenes/setup.ts';

/**
 * The renderer's settings from the parameter values: the sphere radius in multiples of the
 * spacing, and the colour map's top at the scene's free-fall speed √(2gH) (or 5 % density error).
 */
export function renderSettings(v: ParamValues, setup: SceneSetup): Partial<RenderSettings> {
  return {
    view: v.view,
    colorMode: v.color,
    smoothingIterations: v.iterations,
    smoothing: v.smoothing,
    particleRadius: v.radius * setup.params.particleSpacing,
    resolutionScale: v.scale,
    cullToFluid: v.cull,
    absorption: v.absorption,
    spray: v.spray,
    inspect: v.inspect >= 0,
    colorRange: colorRange(v.color, v, setup),
  };
}

/** The top of the colour map for a colour mode: 5 % density deviation, or the free-fall speed √(2gH). */
export function colorRange(mode: ColorMode, v: ParamValues, setup: SceneSetup): number {
  return mode === 'density' ? 0.05 : Math.sqrt(2 * Math.abs(v.gravity) * (setup.scene.domain.max[1] - setup.scene.domain.min[1])) || 1;
}
