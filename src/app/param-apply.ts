import { PARAMS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValues, type ParamError } from '../params/validate.ts';
import { renderSettings } from '../scenes/render-settings.ts';
import { SCENES } from '../scenes/catalog.ts';
import { pushCompiledIn, type AppCore } from './app-core.ts';
import { changedKeys, valuesAfter } from './param-changes.ts';

/**
 * Parameter application: a change checked against the schema, merged into the values
 * (src/app/param-changes.ts says what a change becomes) and applied, each changed key rebuilding
 * only what it touches (PARAMS[key].effect: a refill, new physical parameters, or the rendering
 * alone). Here, apart from the FluidApp, so that what a change costs reads in one place.
 */

/**
 * Applies new values. An invalid one is rejected (and returned) while the others apply. A new scene
 * starts from that scene's defaults, overridden by the other values given in the same call.
 */
export function changeParams(core: AppCore, changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]> {
  return core.serialise(async () => {
    const { values: accepted, errors } = checkValues(Object.entries(changes));
    const next = valuesAfter(core.values, accepted);
    const keys = changedKeys(core.values, next);
    if (keys.length > 0) await apply(core, next, keys);
    return errors;
  });
}

/** Inspects particle `id` (−1: none); an id past the particle count is refused, with a message. */
export async function applyInspect(core: AppCore, id: number): Promise<void> {
  const count = core.simulation.particleCount;
  if (id >= count) {
    core.warn({
      key: 'inspect',
      message: `inspect=${id}: this scene has ${count.toLocaleString('en')} particles (ids 0 to ${(count - 1).toLocaleString('en')}), so nothing is inspected.`,
    });
    console.warn(`fluid: inspect=${id} is past the last particle id ${count - 1}; nothing is inspected`);
  } else core.warn({ key: 'inspect', message: null });
  await core.simulation.setInspected(id >= 0 && id < count ? id : null);
  core.inspectionStale = true;
}

async function apply(core: AppCore, next: ParamValues, keys: ParamKey[]): Promise<void> {
  const effects = new Set(keys.map((k) => PARAMS[k].effect));
  const previous = core.values;
  const simulation = core.simulation;
  core.values = next;
  if (keys.includes('paused')) core.running = !next.paused;
  if (keys.includes('pipeline') && next.pipeline) core.running = false;
  if (keys.includes('sort')) await simulation.setSortMethod(next.sort);
  if (keys.includes('index')) await simulation.setIndexMethod(next.index);
  if (keys.includes('interaction') || keys.includes('scene')) await simulation.setInteractionEnabled(pushCompiledIn(SCENES[next.scene], next));
  if (keys.includes('stats') && next.stats) await simulation.readouts.enableStats();
  if (keys.includes('substeps')) core.scheduler.setMaxSteps(next.substeps);
  if (effects.has('reset')) {
    core.scheduler.restart();
    await core.refill();
    if (previous.scene !== next.scene) core.frameScene();
    core.events.emit('reset', { particles: simulation.particleCount });
  } else if (effects.has('physics')) await core.updateParameters();
  if (keys.includes('inspect') || effects.has('reset')) await applyInspect(core, next.inspect);
  await core.renderer.setSettings(renderSettings(next, core.setup));
  core.checkTimeStep();
  core.events.emit('change', { values: next, keys });
}
