import type { GpuProfiler } from '../gpu/profiler.ts';
import type { ColorMode } from '../render/settings.ts';
import type { Simulation } from '../sim/simulation.ts';
import { PASS_GUIDE } from './pipeline-guide.ts';

/** A pass run by the pipeline mode: its label, its place in the step, and the step's passes. */
export interface PassRun {
  readonly label: string;
  readonly index: number;
  readonly labels: readonly string[];
}

/** The passes the pipeline mode steps through: the step's, less the inspector's, which changes no particle. */
export function steppedPassLabels(simulation: Simulation): string[] {
  return simulation.passLabels.filter((l) => l !== 'inspect');
}

/**
 * The pipeline mode's passes (→ runs one: Simulation.encodeNextPass) and what the frame should show
 * after them: the colour of what the last one wrote (src/app/pipeline-guide.ts), or the user's own
 * view again once the step is complete.
 */
export class PassStepper {
  private pending = 0;
  /** A pass's colour is shown instead of the user's. */
  private overriding = false;

  /** One more pass in the next frame. */
  request(): void {
    this.pending++;
  }

  /**
   * Encodes the passes asked for. `show`: the colour mode to draw the particles in (as spheres),
   * null for the user's own view, undefined for no change.
   */
  encode(encoder: GPUCommandEncoder, simulation: Simulation, profiler?: GpuProfiler): { passes: PassRun[]; show: ColorMode | null | undefined } {
    const passes: PassRun[] = [];
    for (; this.pending > 0; this.pending--) {
      const labels = steppedPassLabels(simulation);
      const index = simulation.passesDone;
      passes.push({ label: simulation.encodeNextPass(encoder, profiler), index, labels });
    }
    const last = passes.at(-1);
    // A step completed by whole steps (play, →) ends the override too.
    if (!last && !(this.overriding && simulation.passesDone === 0)) return { passes, show: undefined };
    const shown = last && simulation.passesDone > 0 ? (PASS_GUIDE[last.label]?.color ?? null) : null;
    this.overriding = shown !== null;
    return { passes, show: shown };
  }
}
