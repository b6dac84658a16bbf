import { GpuStageError } from '../gpu/errors.ts';
import { WebGpuUnavailableError } from '../gpu/device.ts';
import { CapacityError } from '../sim/capacity.ts';
import { type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValue, checkValues, type ParamError } from '../params/validate.ts';
import { sceneDefaults } from '../scenes/setup.ts';
import { SCENES } from '../scenes/catalog.ts';
import { idleValueNotes } from '../params/applicability.ts';
import { FluidApp } from './fluid-app.ts';
import { sharedGpu } from './shared-gpu.ts';
import { capacityAdvice } from './capacity-advice.ts';
import { errorText } from './error-text.ts';
import type { StartProgress } from './start-progress.ts';

/**
 * The values an instance starts with: the scene's defaults, then the embedding page's defaults,
 * then what the user asked for (URL, attributes, options), then `kept`: the values of the run a
 * Restart replaces. Invalid entries are returned as errors and leave the value before them in
 * force; valid ones the user gave that do not act on the setup (a WCSPH-only value under DFSPH)
 * come back as notes (the kept values are every parameter's, given or not, and get none).
 */
export function resolveValues(
  given: readonly Partial<Record<ParamKey, unknown>>[],
  kept: Partial<Record<ParamKey, unknown>> = {},
): { values: ParamValues; errors: ParamError[]; notes: string[] } {
  const layers = [...given, kept];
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
  const givenKeys = [...new Set(given.flatMap((layer) => Object.keys(layer).filter((key) => layer[key as ParamKey] !== undefined)))] as ParamKey[];
  return { values, errors, notes: idleValueNotes(givenKeys, values, SCENES[values.scene]) };
}

/** The notes for the values of a change that were accepted but do not act on the setup now in force. */
export function idleChangeNotes(changes: Partial<Record<ParamKey, unknown>>, errors: readonly ParamError[], values: ParamValues): string[] {
  const accepted = (Object.keys(changes) as ParamKey[]).filter((key) => !errors.some((e) => e.key === key));
  return idleValueNotes(accepted, values, SCENES[values.scene]);
}

/** A failure to start, in words for the page. */
export function describeStartFailure(error: unknown, values?: Readonly<ParamValues>): string {
  if (error instanceof WebGpuUnavailableError) return error.message;
  if (error instanceof CapacityError) {
    const advice = values ? capacityAdvice(error, values) : null;
    return `Too many particles for this GPU: ${error.message}${advice ? ` ${advice}` : ''}`;
  }
  if (error instanceof GpuStageError) return `GPU pass "${error.stage}" failed to build: ${error.message}`;
  return `The simulation could not start: ${errorText(error)}`;
}

/** Starts the app of `values` on the shared device; `onProgress` hears how far the start has got (the fill, the upload, the shaders). */
export async function launchApp(canvas: HTMLCanvasElement, values: ParamValues, onProgress?: (progress: StartProgress) => void): Promise<FluidApp> {
  const gpu = await sharedGpu();
  return FluidApp.create(canvas, gpu, values, onProgress);
}
