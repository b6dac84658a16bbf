import type { GpuProfiler } from '../gpu/profiler.ts';
import type { SimStage } from './stage.ts';

/**
 * Encodes a step's passes, whole or one at a time (the slides' pipeline made visible: `pipeline=1`),
 * and says where a step begun pass by pass stands, for what the views may read mid-step. The last
 * pass of `passes()` is the timestep pass, which closes a step and counts it.
 */
export class StepCursor {
  /** The next pass encodeNext runs (0: none of the step yet). */
  private cursor = 0;
  private stepCount = 0;

  constructor(private readonly passes: () => readonly SimStage[]) {}

  /** Steps encoded since the start or the last restart. */
  get steps(): number {
    return this.stepCount;
  }

  /** The passes of the step begun pass by pass that have run (0: at a step's boundary). */
  get done(): number {
    return this.cursor;
  }

  /** New particles: no step has run on them. */
  restart(): void {
    this.cursor = 0;
    this.stepCount = 0;
  }

  /**
   * Encodes one step (a step begun pass by pass is finished: its remaining passes are this step).
   * `beforeClock`, if given, is encoded just before the timestep pass (the inspector reads the step there).
   */
  encodeStep(encoder: GPUCommandEncoder, profiler?: GpuProfiler, beforeClock?: SimStage): void {
    const passes = this.passes();
    for (const pass of passes.slice(this.cursor, -1)) pass.encode(encoder, profiler);
    this.cursor = 0;
    beforeClock?.encode(encoder);
    passes[passes.length - 1].encode(encoder, profiler);
    this.stepCount++;
  }

  /** Encodes the next pass of the step and returns its label; running every pass this way gives exactly one encodeStep's state. */
  encodeNext(encoder: GPUCommandEncoder, profiler?: GpuProfiler): string {
    const passes = this.passes();
    const pass = passes[this.cursor];
    pass.encode(encoder, profiler);
    this.cursor = (this.cursor + 1) % passes.length;
    if (this.cursor === 0) this.stepCount++;
    return pass.label;
  }

  /** Runs the rest of a step begun pass by pass (before anything that rebuilds the passes). */
  finish(device: GPUDevice): void {
    if (this.cursor === 0) return;
    const encoder = device.createCommandEncoder({ label: 'finish the step' });
    while (this.cursor !== 0) this.encodeNext(encoder);
    device.queue.submit([encoder.finish()]);
  }

  /**
   * Whether the step's state is in the sorted copy now: between the reorder and the solver's last
   * pass, the passes read and write it in the sorted order, and `current` is still the last step's.
   */
  get stateIsSorted(): boolean {
    const labels = this.midStepLabels;
    return labels !== null && this.cursor > labels.indexOf('reorder') && this.cursor < labels.length - 1;
  }

  /**
   * Where the voxel offsets stand: 'complete' outside a step begun pass by pass; mid-step 'pending'
   * until the offsets pass has run (before it the buffer holds the counts, or the last step's offsets),
   * then 'unordered' until the reorder (no positions are in their order) and 'sorted' after it.
   */
  get offsets(): 'complete' | 'pending' | 'unordered' | 'sorted' {
    const labels = this.midStepLabels;
    if (!labels) return 'complete';
    if (this.cursor < Math.max(labels.indexOf('prefix-sum'), labels.indexOf('grid-index')) + 1) return 'pending';
    return this.cursor > labels.indexOf('reorder') ? 'sorted' : 'unordered';
  }

  /**
   * The step's pass labels while a step is begun pass by pass, else null: outside one nothing
   * depends on them (and the frame loop may ask while a rebuild has no passes yet).
   */
  private get midStepLabels(): string[] | null {
    return this.cursor === 0 ? null : this.passes().map((p) => p.label);
  }
}
