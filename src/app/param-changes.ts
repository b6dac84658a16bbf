import type { ParamKey, ParamValues } from '../params/schema.ts';
import { SOLVER_DEFAULTS, sceneDefaults } from '../scenes/setup.ts';

/**
 * The values after a change: a new scene starts from that scene's defaults (keeping the page's
 * own settings), a new solver from its defaults, and the values given in the same change
 * override either.
 */
export function valuesAfter(current: ParamValues, accepted: Partial<ParamValues>): ParamValues {
  if (accepted.scene !== undefined && accepted.scene !== current.scene) return { ...sceneDefaults(accepted.scene, accepted.solver), ...keepPageValues(current), ...accepted };
  if (accepted.solver !== undefined && accepted.solver !== current.solver) return { ...current, ...SOLVER_DEFAULTS[accepted.solver], ...accepted };
  return { ...current, ...accepted };
}

/** The keys whose values differ. */
export function changedKeys(before: ParamValues, after: ParamValues): ParamKey[] {
  return (Object.keys(after) as ParamKey[]).filter((k) => after[k] !== before[k]);
}

/** Page-level values that survive a change of scene (the scene's physics defaults do not). */
function keepPageValues(v: ParamValues): Partial<ParamValues> {
  return { stats: v.stats, controls: v.controls, paused: v.paused, view: v.view, color: v.color, iterations: v.iterations, smoothing: v.smoothing, scale: v.scale, interaction: v.interaction };
}
