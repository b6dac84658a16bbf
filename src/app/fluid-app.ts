import type { GpuContext } from '../gpu/device.ts';
import type { ParamKey, ParamValues } from '../params/schema.ts';
import type { ParamError } from '../params/validate.ts';
import type { OrbitCamera } from '../render/camera.ts';
import type { Renderer } from '../render/renderer.ts';
import { renderSettings } from '../scenes/render-settings.ts';
import type { SceneSetup } from '../scenes/setup.ts';
import type { Simulation } from '../sim/simulation.ts';
import type { Interaction } from '../sim/uniforms.ts';
import { AppCore, pushCompiledIn } from './app-core.ts';
import type { AppWarning, FluidAppEvents } from './app-events.ts';
import type { Emitter } from './emitter.ts';
import { FrameEncoder, canvasContext } from './frame-encoder.ts';
import { FrameLoop } from './frame-loop.ts';
import { applyInspect, changeParams } from './param-apply.ts';
import { pickParticle } from './pick.ts';
import type { Ray, SimulationPace } from './push-geometry.ts';
import { readState } from '../sim/probe.ts';
import type { StartProgress } from './start-progress.ts';
import { recordApp } from './app-recording.ts';
import type { LiveSeries } from './live-series.ts';
import type { RecordOptions } from './video-recording.ts';

/**
 * One simulation with its renderer in one canvas: the page, the custom element and the
 * programmatic API are thin shells over it. It holds the parts together and answers for them: the
 * shared state and the scene's (re)building (src/app/app-core.ts), each frame's encoding
 * (src/app/frame-encoder.ts, driven by src/app/frame-loop.ts), what a frame reads back, with the
 * blow-up handling (src/app/frame-report.ts), and the parameter application
 * (src/app/param-apply.ts).
 */
export class FluidApp {
  readonly events: Emitter<FluidAppEvents>;
  readonly camera: OrbitCamera;
  readonly simulation: Simulation;
  readonly renderer: Renderer;
  private loop: FrameLoop | null = null;

  private constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly core: AppCore,
    private readonly frames: FrameEncoder,
  ) {
    this.events = core.events;
    this.camera = core.camera;
    this.simulation = core.simulation;
    this.renderer = core.renderer;
  }

  /** Starts the app of `values` in `canvas`; `onProgress` hears how far the start has got (src/app/start-progress.ts). */
  static async create(canvas: HTMLCanvasElement, gpu: GpuContext, values: ParamValues, onProgress?: (progress: StartProgress) => void): Promise<FluidApp> {
    const { context, format } = canvasContext(canvas, gpu);
    const core = await AppCore.build(gpu, values, format, onProgress);
    const app = new FluidApp(canvas, core, new FrameEncoder(core, canvas, context));
    // The statistics reduction also feeds the NaN guard and the dt estimate: always built.
    await core.simulation.readouts.enableStats();
    await applyInspect(core, values.inspect);
    core.checkTimeStep();
    app.loop = new FrameLoop(
      (frameMs) => app.frames.encode(frameMs),
      () => app.frames.busy,
      (error) => core.failed(error, 'frame failed'),
    );
    return app;
  }

  get params(): Readonly<ParamValues> {
    return this.core.values;
  }

  get isRunning(): boolean {
    return this.core.running;
  }

  /** The warnings in force now (a listener attached late sees these first). */
  get warnings(): AppWarning[] {
    return this.core.warnings.current;
  }

  /** The live validation's readings since the last reset (src/app/live-series.ts). */
  get series(): LiveSeries {
    return this.core.run.series;
  }

  get scene(): SceneSetup {
    return this.core.setup;
  }

  get gpuContext(): GpuContext {
    return this.core.gpu;
  }

  play(): void {
    this.core.running = true;
  }

  pause(): void {
    this.core.running = false;
  }

  /** Advances exactly `count` steps (paused or not) in the next frame. */
  step(count = 1): void {
    if (!Number.isInteger(count) || count < 1) throw new RangeError(`step count must be a whole number ≥ 1, got ${count}`);
    this.frames.requestSteps(count);
  }

  /**
   * Runs the next pass of the step in the next frame (the pipeline mode's →), pausing first; the
   * particles are then coloured by what it wrote (src/app/pipeline-guide.ts) until the step ends.
   */
  stepPass(): void {
    this.core.running = false;
    this.frames.requestPass();
  }

  /**
   * Records `seconds` of simulated time from the current state as a frame-exact WebM of the canvas
   * (src/app/app-recording.ts); the display loop waits meanwhile.
   */
  record(options: RecordOptions): Promise<Blob> {
    return recordApp(this.core, this.frames, this.canvas, options);
  }

  /** Refills the scene's fluid at rest. */
  reset(): Promise<void> {
    const core = this.core;
    return core.serialise(async () => {
      await core.refill();
      this.frames.dropSteps();
      await core.renderer.setSettings(renderSettings(core.values, core.setup));
      core.events.emit('reset', { particles: core.simulation.particleCount });
    });
  }

  /** Puts the camera back where the scene frames it. */
  resetCamera(): void {
    this.core.frameScene();
  }

  /** Pauses or resumes the frame loop (an instance scrolled out of view stops drawing). */
  setVisible(visible: boolean): void {
    this.loop?.setVisible(visible);
  }

  /** Where the user pushes, or null; ignored unless the scene offers it and the parameter is on. */
  setInteraction(interaction: Interaction | null): void {
    if (this.pushEnabled) this.core.simulation.setInteraction(interaction);
  }

  /** Whether the push is compiled in: the scene offers it and the parameter asks for it. */
  get pushEnabled(): boolean {
    return pushCompiledIn(this.core.setup.scene, this.core.values);
  }

  /** How fast simulated time runs now: measured over about the last second, else from the last frame. */
  get pace(): SimulationPace {
    return this.frames.pace;
  }

  /** Whether timestamp queries exist (only once the stats have been shown). */
  get hasProfiler(): boolean {
    return this.frames.hasProfiler;
  }

  /**
   * Applies new values. Each one is checked against the schema: an invalid one is rejected (and
   * returned) while the others apply. A new scene starts from that scene's defaults, overridden by
   * the other values given in the same call.
   */
  setParams(changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]> {
    return changeParams(this.core, changes);
  }

  /**
   * Picks the particle under a pointer ray (src/app/pick.ts) and inspects it; null when the ray
   * passes by every particle. Reads the positions back once (a click, not every frame).
   */
  async pickAt(ray: Ray): Promise<number | null> {
    const state = await readState(this.simulation);
    const id = pickParticle(ray, state.positions, state.ids, this.renderer.current.particleRadius);
    if (id !== null) await this.setParams({ inspect: id });
    return id;
  }

  destroy(): void {
    const core = this.core;
    if (core.destroyed) return;
    core.destroyed = true;
    this.loop?.stop();
    core.simulation.destroy();
    core.renderer.destroy();
    this.frames.destroy();
    core.events.clear();
  }
}
