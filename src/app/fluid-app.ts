import type { GpuContext } from '../gpu/device.ts';
import { GpuProfiler, type PassTiming } from '../gpu/profiler.ts';
import { PARAMS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValues, type ParamError } from '../params/validate.ts';
import { OrbitCamera, framingPose } from '../render/camera.ts';
import { Renderer } from '../render/renderer.ts';
import { colorRange, renderSettings } from '../scenes/render-settings.ts';
import { frameInputs } from './frame-inputs.ts';
import { SCENES } from '../scenes/catalog.ts';
import { buildScene, sceneParameters, type SceneSetup } from '../scenes/setup.ts';
import type { FluidStats } from '../sim/passes/stats.ts';
import { Simulation } from '../sim/simulation.ts';
import { pickParticle } from './pick.ts';
import { PassStepper, type PassRun } from './pass-stepper.ts';
import type { Ray } from './push-geometry.ts';
import { pbfSettings, solverOf } from '../physics/parameters.ts';
import type { Interaction } from '../sim/uniforms.ts';
import { cflNumber, initialTimeStep } from '../physics/timestep.ts';
import { Emitter } from './emitter.ts';
import { StabilityGuard } from './stability-guard.ts';
import { StepScheduler } from './step-scheduler.ts';
import { LiveValidation, type LiveError } from './live-validation.ts';
import { cflAboveBound, fixedTimeStepWarning } from './cfl-warning.ts';
import type { AppWarning, FluidAppEvents } from './app-events.ts';
import { blowUpMessage, blowUpReason, halvedTimeStep } from './blow-up.ts';
import { changedKeys, valuesAfter } from './param-changes.ts';
import { SpeedMeter } from './speed-meter.ts';
import { FrameLoop } from './frame-loop.ts';
import type { SimulationPace } from './push-geometry.ts';

/**
 * One simulation with its renderer in one canvas: encodes each frame (src/app/frame-loop.ts calls
 * it), applies parameter changes (rebuilding only what each change needs: src/app/param-changes.ts
 * says what a change becomes, PARAMS[key].effect what it touches), handles a blow-up
 * (src/app/blow-up.ts), and reports statistics and errors. The page, the custom element and the
 * programmatic API are thin shells over it.
 */
export class FluidApp {
  readonly events = new Emitter<FluidAppEvents>();
  readonly camera: OrbitCamera;
  private values: ParamValues;
  private setup: SceneSetup;
  private running: boolean;
  private destroyed = false;
  private loop: FrameLoop | null = null;
  private simTime = 0;
  private pendingSteps = 0;
  private readonly passStepper = new PassStepper();
  /** Timestamp queries only while the stats are shown (created on first use). */
  private profilerInstance?: GpuProfiler;
  private lastFluidStats: FluidStats | null = null;
  private framesInFlight = 0;
  private frameIndex = 0;
  private lastGpuDone = 0;
  /** The last frame's steps and wall interval [ms] (the pace before a second of it is measured). */
  private lastFrame = { steps: 0, wallMs: 0 };
  private dtEstimate: number;
  private readonly scheduler: StepScheduler;
  private readonly guard = new StabilityGuard();
  private readonly speed = new SpeedMeter();
  private escapedReported = 0;
  private readonly activeWarnings = new Map<AppWarning['key'], string>();
  private readonly live = new LiveValidation();
  private lastLiveError: LiveError | null = null;
  /** A particle was picked or the state replaced: inspect it even if no step runs. */
  private inspectionStale = false;
  /** Counts resets: a live-error readback from before the last one is of another scene or run. */
  private resetCount = 0;
  private queue: Promise<unknown> = Promise.resolve();
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;

  private get profiler(): GpuProfiler {
    this.profilerInstance ??= new GpuProfiler(this.gpu.device);
    return this.profilerInstance;
  }

  private warn(warning: AppWarning): void {
    if (warning.message === null) {
      if (!this.activeWarnings.delete(warning.key)) return;
    } else {
      if (this.activeWarnings.get(warning.key) === warning.message) return;
      this.activeWarnings.set(warning.key, warning.message);
    }
    this.events.emit('warning', warning);
  }

  private constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly gpu: GpuContext,
    values: ParamValues,
    setup: SceneSetup,
    readonly simulation: Simulation,
    readonly renderer: Renderer,
    context: GPUCanvasContext,
    format: GPUTextureFormat,
  ) {
    this.values = values;
    this.setup = setup;
    this.running = !values.paused && !values.pipeline;
    this.context = context;
    this.format = format;
    this.camera = new OrbitCamera(scenePose(setup));
    this.scheduler = new StepScheduler(values.substeps);
    this.dtEstimate = this.expectedDt();
  }

  static async create(canvas: HTMLCanvasElement, gpu: GpuContext, values: ParamValues): Promise<FluidApp> {
    const context = canvas.getContext('webgpu');
    if (!context) throw new Error('This canvas cannot give a WebGPU context (it may already have a 2D or WebGL one).');
    const format = navigator.gpu.getPreferredCanvasFormat();
    context.configure({ device: gpu.device, format, alphaMode: 'opaque' });
    const setup = buildScene(values.scene, values);
    const simulation = await Simulation.create(gpu.device, {
      params: setup.params,
      positions: setup.positions,
      sort: values.sort,
      index: values.index,
      interaction: setup.scene.interaction && values.interaction,
    });
    const renderer = await Renderer.create(gpu.device, format, renderSettings(values, setup));
    const app = new FluidApp(canvas, gpu, values, setup, simulation, renderer, context, format);
    // The statistics reduction also feeds the NaN guard and the dt estimate: always built.
    await simulation.enableStats();
    await app.applyInspect(values.inspect);
    app.checkTimeStep();
    app.loop = new FrameLoop(
      (frameMs) => app.encodeFrame(frameMs),
      // Also skipped while a change of solver builds its passes: a frame then has no step to run.
      () => app.framesInFlight >= app.scheduler.maxFramesInFlight || !app.simulation.stepsReady,
      (error) => app.events.emit('error', { message: `frame failed: ${error instanceof Error ? error.message : String(error)}`, error }),
    );
    return app;
  }

  get params(): Readonly<ParamValues> {
    return this.values;
  }

  get isRunning(): boolean {
    return this.running;
  }

  /** The warnings in force now (a listener attached late sees these first). */
  get warnings(): AppWarning[] {
    return [...this.activeWarnings].map(([key, message]) => ({ key, message }));
  }

  get scene(): SceneSetup {
    return this.setup;
  }

  get gpuContext(): GpuContext {
    return this.gpu;
  }

  play(): void {
    this.running = true;
  }

  pause(): void {
    this.running = false;
  }

  /** Advances exactly `count` steps (paused or not) in the next frame. */
  step(count = 1): void {
    if (!Number.isInteger(count) || count < 1) throw new RangeError(`step count must be a whole number ≥ 1, got ${count}`);
    this.pendingSteps += count;
  }

  /**
   * Runs the next pass of the step in the next frame (the pipeline mode's →), pausing first; the
   * particles are then coloured by what it wrote (src/app/pipeline-guide.ts) until the step ends.
   */
  stepPass(): void {
    this.running = false;
    this.passStepper.request();
  }

  /** Refills the scene's fluid at rest. */
  reset(): Promise<void> {
    return this.serialise(async () => {
      await this.refill();
      this.pendingSteps = 0;
      await this.renderer.setSettings(renderSettings(this.values, this.setup));
      this.events.emit('reset', { particles: this.simulation.particleCount });
    });
  }

  /** Puts the camera back where the scene frames it. */
  resetCamera(): void {
    this.camera.pose = scenePose(this.setup);
  }

  /** Pauses or resumes the frame loop (an instance scrolled out of view stops drawing). */
  setVisible(visible: boolean): void {
    this.loop?.setVisible(visible);
  }

  /** Where the user pushes, or null; ignored unless the scene offers it and the parameter is on. */
  setInteraction(interaction: Interaction | null): void {
    if (this.pushEnabled) this.simulation.setInteraction(interaction);
  }

  /** Whether the push is compiled in: the scene offers it and the parameter asks for it. */
  get pushEnabled(): boolean {
    return this.setup.scene.interaction && this.values.interaction;
  }

  /** How fast simulated time runs now: measured over about the last second, else from the last frame. */
  get pace(): SimulationPace {
    const perFrame = this.lastFrame.steps * this.dtEstimate;
    const measured = this.speed.speed;
    const estimated = this.lastFrame.wallMs > 0 ? perFrame / (this.lastFrame.wallMs / 1000) : 0;
    return { perWallSecond: this.running && measured > 0 ? measured : estimated, perFrame, dt: this.dtEstimate };
  }

  /** Whether timestamp queries exist (only once the stats have been shown). */
  get hasProfiler(): boolean {
    return this.profilerInstance !== undefined;
  }

  /**
   * Applies new values. Each one is checked against the schema: an invalid one is rejected (and
   * returned) while the others apply. A new scene starts from that scene's defaults, overridden by
   * the other values given in the same call.
   */
  setParams(changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]> {
    return this.serialise(async () => {
      const { values: accepted, errors } = checkValues(Object.entries(changes));
      const next = valuesAfter(this.values, accepted);
      const keys = changedKeys(this.values, next);
      if (keys.length > 0) await this.apply(next, keys);
      return errors;
    });
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.loop?.stop();
    this.simulation.destroy();
    this.renderer.destroy();
    this.profilerInstance?.destroy();
    this.context.unconfigure();
    this.events.clear();
  }

  private async apply(next: ParamValues, keys: ParamKey[]): Promise<void> {
    const effects = new Set(keys.map((k) => PARAMS[k].effect));
    const previous = this.values;
    this.values = next;
    if (keys.includes('paused')) this.running = !next.paused;
    if (keys.includes('pipeline') && next.pipeline) this.running = false;
    if (keys.includes('sort')) await this.simulation.setSortMethod(next.sort);
    if (keys.includes('index')) await this.simulation.setIndexMethod(next.index);
    if (keys.includes('interaction') || keys.includes('scene')) await this.simulation.setInteractionEnabled(SCENES[next.scene].interaction && next.interaction);
    if (keys.includes('stats') && next.stats) await this.simulation.enableStats();
    if (keys.includes('substeps')) this.scheduler.setMaxSteps(next.substeps);
    if (effects.has('reset')) {
      this.scheduler.restart();
      await this.refill();
      if (previous.scene !== next.scene) this.camera.pose = scenePose(this.setup);
      this.events.emit('reset', { particles: this.simulation.particleCount });
    } else if (effects.has('physics')) await this.updateParameters();
    if (keys.includes('inspect') || effects.has('reset')) await this.applyInspect(next.inspect);
    await this.renderer.setSettings(renderSettings(next, this.setup));
    this.checkTimeStep();
    this.events.emit('change', { values: next, keys });
  }

  /**
   * Picks the particle under a pointer ray (src/app/pick.ts) and inspects it; null when the ray
   * passes by every particle. Reads the positions back once (a click, not every frame).
   */
  async pickAt(ray: Ray): Promise<number | null> {
    const state = await this.simulation.readState();
    const id = pickParticle(ray, state.positions, state.ids, this.renderer.current.particleRadius);
    if (id !== null) await this.setParams({ inspect: id });
    return id;
  }

  /** Inspects particle `id` (−1: none); an id past the particle count is refused, with a message. */
  private async applyInspect(id: number): Promise<void> {
    const count = this.simulation.particleCount;
    if (id >= count) {
      this.warn({
        key: 'inspect',
        message: `inspect=${id}: this scene has ${count.toLocaleString('en')} particles (ids 0 to ${(count - 1).toLocaleString('en')}), so nothing is inspected.`,
      });
      console.warn(`fluid: inspect=${id} is past the last particle id ${count - 1}; nothing is inspected`);
    } else this.warn({ key: 'inspect', message: null });
    await this.simulation.setInspected(id >= 0 && id < count ? id : null);
    this.inspectionStale = true;
  }

  /** Fills the scene anew from the current values: new particles, new parameters, clocks and checkpoints reset. */
  private async refill(): Promise<void> {
    this.setup = buildScene(this.values.scene, this.values);
    await this.simulation.setParameters(this.setup.params);
    this.simulation.setParticles(this.setup.positions);
    this.afterReset();
  }

  /** The current values' physical parameters for the particles as they are (no refill: only the parameters are computed). */
  private async updateParameters(): Promise<void> {
    this.setup = { ...this.setup, params: sceneParameters(this.values.scene, this.values) };
    await this.simulation.setParameters(this.setup.params);
    this.dtEstimate = this.expectedDt();
  }

  private afterReset(): void {
    this.resetCount++;
    this.simTime = 0;
    this.lastFluidStats = null;
    this.lastLiveError = null;
    this.live.reset();
    this.guard.clear();
    this.speed.clear();
    this.escapedReported = 0;
    this.dtEstimate = this.expectedDt();
    this.warn({ key: 'unstable', message: null });
    this.warn({ key: 'escaped', message: null });
  }

  /** dt before the GPU reports one: the fixed dt, or the adaptive first step. */
  private expectedDt(): number {
    const p = this.setup.params;
    return p.timeStepping === 'fixed' ? p.timeStep : initialTimeStep(p);
  }

  /** Flags a fixed dt above the acoustic CFL bound at once, before anything explodes. */
  private checkTimeStep(): void {
    this.warn({ key: 'cfl', message: fixedTimeStepWarning(this.setup.params) });
  }

  /** Runs parameter changes one after another, so a reset never races a rebuild. */
  private serialise<T>(task: () => Promise<T>): Promise<T> {
    const run = this.queue.then(task, task);
    this.queue = run.catch(() => undefined);
    return run.catch((error: unknown) => {
      this.events.emit('error', { message: error instanceof Error ? error.message : String(error), error });
      throw error;
    });
  }

  private encodeFrame(frameMs: number): void {
    this.resizeToCanvas();
    const device = this.gpu.device;
    const encoder = device.createCommandEncoder({ label: 'frame' });
    const timed = this.values.stats;
    const frame = ++this.frameIndex;
    if (timed) this.profiler.begin();
    const steps =
      this.pendingSteps > 0
        ? this.pendingSteps
        : this.running
          ? this.scheduler.steps({ realtime: this.values.realtime, wallFrameMs: frameMs, dt: this.dtEstimate })
          : 0;
    this.pendingSteps = 0;
    this.lastFrame = { steps, wallMs: frameMs };
    // Only the first step of a frame is timed: the profiler has a fixed number of slots per frame.
    for (let s = 0; s < steps; s++) this.simulation.encodeStep(encoder, timed && s === 0 ? this.profiler : undefined, s === steps - 1);
    const passes = this.encodePasses(encoder, timed);
    if (steps === 0 && this.inspectionStale) this.simulation.encodeInspection(encoder);
    this.inspectionStale = false;
    const inspection = this.simulation.encodeInspectionReadback(encoder);
    const statsEncoded = this.simulation.encodeStats(encoder);
    const slot = statsEncoded && steps > 0 ? this.guard.checkpointSlot(frame) : null;
    if (slot !== null) this.simulation.encodeCheckpoint(encoder, slot);
    const liveError = timed ? this.live.encode(encoder, this.simulation, this.setup.scene, this.setup.params, performance.now()) : null;
    this.renderer.encode(
      encoder,
      this.context.getCurrentTexture().createView(),
      frameInputs(this.simulation, this.setup.params, this.camera.matrices(this.canvas.width / this.canvas.height)),
      timed ? this.profiler : undefined,
    );
    if (timed) this.profiler.resolve(encoder);
    const submitted = performance.now();
    device.queue.submit([encoder.finish()]);
    this.framesInFlight++;
    void device.queue.onSubmittedWorkDone().then(() => {
      const done = performance.now();
      // The GPU's share of this frame: from when it could start on it to when it finished.
      this.scheduler.frameDone(done - Math.max(submitted, this.lastGpuDone), steps);
      this.lastGpuDone = done;
    }).finally(() => this.framesInFlight--);
    this.report(frame, frameMs, steps, statsEncoded, timed).catch((e: unknown) => this.readbackFailed(e));
    for (const pass of passes) this.events.emit('pass', pass);
    if (inspection)
      inspection()
        .then((values) => {
          if (!this.destroyed && this.simulation.inspected !== null) this.events.emit('inspection', values);
        })
        .catch((e: unknown) => this.readbackFailed(e));
    const resetCount = this.resetCount;
    if (liveError)
      liveError()
        .then((e) => {
          if (!this.destroyed && resetCount === this.resetCount) this.lastLiveError = e;
        })
        .catch((e: unknown) => this.readbackFailed(e));
  }

  /**
   * The passes stepPass() asked for; mid-step the particles as spheres in the colour of what the
   * last one wrote, after the step the user's view again. Takes effect when that colour's pipeline
   * is built (the first time, a frame or more later).
   */
  private encodePasses(encoder: GPUCommandEncoder, timed: boolean): PassRun[] {
    const { passes, show } = this.passStepper.encode(encoder, this.simulation, timed ? this.profiler : undefined);
    if (show === undefined) return passes;
    const colorMode = show ?? this.values.color;
    const settings = { colorMode, view: show ? ('spheres' as const) : this.values.view, colorRange: colorRange(colorMode, this.values, this.setup) };
    const now = this.renderer.current;
    if (settings.colorMode !== now.colorMode || settings.view !== now.view)
      void this.serialise(async () => {
        await this.renderer.setSettings(settings);
        this.events.emit('render', this.renderer.current);
      });
    return passes;
  }

  /**
   * A readback still in flight when its buffer goes (a rebuilt simulation, a restart, device loss:
   * the device's loss may be reported after the aborted map) fails with an AbortError: expected,
   * not an error. Anything else, the user is told.
   */
  private readbackFailed(error: unknown): void {
    if (this.destroyed || (error instanceof DOMException && error.name === 'AbortError')) return;
    console.error('fluid: reading GPU results back failed', error);
    this.warn({ key: 'readback', message: `Reading results back from the GPU failed: ${error instanceof Error ? error.message : String(error)}` });
  }

  private async report(frame: number, frameMs: number, steps: number, statsEncoded: boolean, timed: boolean): Promise<void> {
    const stepLabels = new Set(this.simulation.passLabels);
    const [timings, fluid] = await Promise.all([timed ? this.profiler.collect() : Promise.resolve(null), statsEncoded ? this.simulation.collectStats() : Promise.resolve(null)]);
    if (this.destroyed) return;
    if (fluid) {
      this.lastFluidStats = fluid;
      if (this.guardCheck(frame, fluid)) return;
      this.simTime = fluid.step.time;
      if (fluid.step.dt > 0) this.dtEstimate = fluid.step.dt;
      this.speed.note(fluid.step.time);
      if (fluid.step.escaped > this.escapedReported) {
        this.escapedReported = fluid.step.escaped;
        this.warn({ key: 'escaped', message: `${fluid.step.escaped} particles got more than h out of the tank and were put back (a sign of an unstable step).` });
      }
      this.warn({
        key: 'dt-floor',
        message: fluid.step.limitedBy === 'minimum' ? 'The adaptive time step is at its floor of 1e-7 s: the simulation is barely advancing. Lower k or the viscosity.' : null,
      });
    }
    if (!timed) return;
    const sum = (filter: (t: PassTiming) => boolean) => (timings ? timings.filter(filter).reduce((s, t) => s + t.ms, 0) : null);
    const p = this.setup.params;
    const vmax = this.lastFluidStats?.maxSpeed;
    const dt = this.lastFluidStats?.step.dt ?? this.dtEstimate;
    const cfl = vmax !== undefined ? cflNumber(p, dt, vmax) : null;
    this.events.emit('stats', {
      fps: frameMs > 0 ? 1000 / frameMs : 0,
      frameMs,
      stepMs: steps > 0 ? sum((t) => stepLabels.has(t.label)) : null,
      renderMs: sum((t) => !stepLabels.has(t.label)),
      passes: timings ?? [],
      particles: this.simulation.particleCount,
      stepsPerFrame: steps,
      simTime: this.simTime,
      dt,
      limitedBy: p.timeStepping === 'adaptive' ? (this.lastFluidStats?.step.limitedBy ?? null) : null,
      solver: solverOf(p),
      solves: solverOf(p) === 'dfsph' ? (this.lastFluidStats?.step.solves ?? null) : null,
      constraintIterations: solverOf(p) === 'pbf' ? pbfSettings(p).iterations : null,
      speed: this.speed.speed,
      escaped: this.lastFluidStats?.step.escaped ?? 0,
      fluid: this.lastFluidStats,
      cfl,
      cflWarning: cfl !== null && cflAboveBound(cfl, p.timeStepping === 'adaptive'),
      validation: this.lastLiveError,
    });
  }

  /** Checks a frame's statistics for a blow-up and handles it (src/app/blow-up.ts). Returns true when it intervened. */
  private guardCheck(frame: number, fluid: FluidStats): boolean {
    const reason = blowUpReason(fluid, this.setup.params);
    const restore = this.guard.report(frame, reason !== null);
    if (restore === undefined || reason === null) return false;
    const dt = halvedTimeStep(this.values.dt);
    const at = fluid.step.time;
    void this.serialise(async () => {
      this.values = { ...this.values, dt };
      if (restore !== null && this.simulation.restoreCheckpoint(restore)) {
        await this.updateParameters();
        this.guard.clear();
        this.warn({ key: 'unstable', message: blowUpMessage(reason, at, dt, 'restored') });
      } else {
        await this.refill();
        this.warn({ key: 'unstable', message: blowUpMessage(reason, at, dt, 'restarted') });
      }
      this.checkTimeStep();
      this.events.emit('change', { values: this.values, keys: ['dt'] });
    });
    return true;
  }

  private resizeToCanvas(): void {
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    const max = this.gpu.device.limits.maxTextureDimension2D;
    const width = Math.max(1, Math.min(max, Math.round((this.canvas.clientWidth || this.canvas.width) * dpr)));
    const height = Math.max(1, Math.min(max, Math.round((this.canvas.clientHeight || this.canvas.height) * dpr)));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    this.renderer.resize(width, height);
  }
}

function scenePose(setup: SceneSetup) {
  const { domain } = setup.scene;
  return framingPose(domain.min, domain.max, setup.scene.camera.yaw, setup.scene.camera.pitch);
}
