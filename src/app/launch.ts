import { GpuStageError } from '../gpu/errors.ts';
import { WebGpuUnavailableError } from '../gpu/device.ts';
import { CapacityError } from '../sim/capacity.ts';
import { PARAM_KEYS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValue, type ParamError } from '../params/validate.ts';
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
  for (const layer of layers)
    for (const [key, raw] of Object.entries(layer) as [ParamKey, unknown][]) {
      if (key === 'scene' || raw === undefined) continue;
      if (!(PARAM_KEYS as string[]).includes(key)) {
        errors.push({ key, message: `unknown parameter "${key}"; known parameters: ${PARAM_KEYS.join(', ')}.` });
        continue;
      }
      const checked = checkValue(key, raw);
      if (checked.ok) (values as unknown as Record<ParamKey, unknown>)[key] = checked.value;
      else errors.push(checked.error);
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
