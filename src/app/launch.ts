import { GpuStageError } from '../gpu/errors.ts';
import { WebGpuUnavailableError } from '../gpu/device.ts';
import { CapacityError } from '../sim/capacity.ts';
import { type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValue, checkValues, type ParamError } from '../params/validate.ts';
import { sceneDefaults } from '../scenes/setup.ts';
import { FluidApp } from './fluid-app.ts';
import { sharedGpu } from './shared-gpu.ts';

/**
 * The values an instance starts with: the scene's defaults, then the embedding page's defaults,
 * then what the user asked for (URL, attributes, options). Invalid entries are returned as errors
 * and leave the value before them in force.
 */
export function resolveValues(layers: readonly Partial<Record<ParamKey, unknown>>[]): { values: ParamValues; errors: ParamError[] } {
  const errors: ParamError[] = [];
  const merged: Partial<Record<ParamKey, unknown>> = {};
  for (const layer of layers) Object.assign(merged, layer);
  const scene = checkValue('scene', merged.scene ?? 'dam-break');
  if (!scene.ok) errors.push(scene.error);
  const solver = merged.solver === undefined ? undefined : checkValue('solver', merged.solver);
  const values: ParamValues = sceneDefaults(scene.ok ? scene.value : 'dam-break', solver?.ok ? solver.value : undefined);
  for (const layer of layers) {
    const checked = checkValues(Object.entries(layer).filter(([key, raw]) => key !== 'scene' && raw !== undefined));
    Object.assign(values, checked.values);
    errors.push(...checked.errors);
  }
  return { values, errors };
}

/** A failure to start, in words for the page. */
export function describeStartFailure(error: unknown): string {
  if (error instanceof WebGpuUnavailableError) return error.message;
  if (error instanceof CapacityError) return `Too many particles for this GPU: ${error.message}`;
  if (error instanceof GpuStageError) return `GPU pass "${error.stage}" failed to build: ${error.message}`;
  return `The simulation could not start: ${error instanceof Error ? error.message : String(error)}`;
}

export async function launchApp(canvas: HTMLCanvasElement, values: ParamValues): Promise<FluidApp> {
  const gpu = await sharedGpu();
  return FluidApp.create(canvas, gpu, values);
}
