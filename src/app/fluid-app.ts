import type { GpuContext } from '../gpu/device.ts';
import { GpuProfiler, type PassTiming } from '../gpu/profiler.ts';
import { PARAMS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { checkValue, type ParamError } from '../params/validate.ts';
import { OrbitCamera, framingPose } from '../render/camera.ts';
import { Renderer, type RenderSettings } from '../render/renderer.ts';
import { SCENES } from '../scenes/catalog.ts';
import { buildScene, sceneDefaults, type SceneSetup } from '../scenes/setup.ts';
import type { FluidStats } from '../sim/passes/stats.ts';
import { Simulation } from '../sim/simulation.ts';
import type { Interaction } from '../sim/uniforms.ts';
import { Emitter } from './emitter.ts';

/** What the stats overlay shows, once per frame whose GPU results have come back. */
export interface FrameStats {
  readonly fps: number;
  /** Wall time between frames [ms]. */
  readonly frameMs: number;
  /** GPU time of one simulation step [ms] (null without timestamp queries). */
  readonly stepMs: number | null;
  /** GPU time of the frame's rendering [ms]. */
  readonly renderMs: number | null;
  readonly passes: readonly PassTiming[];
  readonly particles: number;
  readonly stepsPerFrame: number;
  /** Simulated time since the last reset [s]. */
  readonly simTime: number;
  readonly fluid: FluidStats | null;
  /** CFL number dt·(c + |v|max)/h of the current dt, c = √k. */
  readonly cfl: number | null;
}

export interface FluidAppEvents {
  stats: FrameStats;
  change: { values: ParamValues; keys: ParamKey[] };
  error: { message: string; error?: unknown };
  reset: { particles: number };
}

/** CFL numbers above this are flagged (explicit SPH is stable for dt ≤ ~0.4 h/c). */
export const CFL_WARNING = 0.4;

/**
 * Frames submitted but not finished on the GPU before the loop waits: without the limit a slow GPU
 * (or SwiftShader) queues frames faster than it runs them, and input and stats lag further and
 * further behind. With it, a slow device shows fewer frames per second, each current.
 */
const MAX_FRAMES_IN_FLIGHT = 2;

/**
 * One simulation with its renderer in one canvas: owns the frame loop, applies parameter changes
 * (rebuilding only what each change needs), and reports statistics and errors. The page, the
 * custom element and the programmatic API are thin shells over it.
 */
export class FluidApp {
  readonly events = new Emitter<FluidAppEvents>();
  readonly camera: OrbitCamera;
  private values: ParamValues;
  private setup: SceneSetup;
  private running: boolean;
  private visible = true;
  private destroyed = false;
  private frameHandle = 0;
  private lastFrameTime = 0;
  private simTime = 0;
  private pendingSteps = 0;
  private profiler: GpuProfiler;
  private lastFluidStats: FluidStats | null = null;
  private framesInFlight = 0;
  private queue: Promise<unknown> = Promise.resolve();
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;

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
    this.running = !values.paused;
    this.context = context;
    this.format = format;
    this.profiler = new GpuProfiler(gpu.device);
    this.camera = new OrbitCamera(scenePose(setup));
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
      interaction: values.interaction,
    });
    const renderer = await Renderer.create(gpu.device, format, renderSettings(values, setup));
    const app = new FluidApp(canvas, gpu, values, setup, simulation, renderer, context, format);
    if (values.stats) await simulation.enableStats();
    app.frameHandle = requestAnimationFrame((t) => app.frame(t));
    return app;
  }

  get params(): Readonly<ParamValues> {
    return this.values;
  }

  get isRunning(): boolean {
    return this.running;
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

  /** Refills the scene's fluid at rest. */
  reset(): Promise<void> {
    return this.serialise(async () => {
      this.setup = buildScene(this.values.scene, this.values);
      await this.simulation.setParameters(this.setup.params);
      this.simulation.setParticles(this.setup.positions);
      this.simTime = 0;
      this.pendingSteps = 0;
      this.lastFluidStats = null;
      await this.renderer.setSettings(renderSettings(this.values, this.setup));
      this.events.emit('reset', { particles: this.simulation.particleCount });
    });
  }

  /** Pauses or resumes the frame loop (an instance scrolled out of view stops drawing). */
  setVisible(visible: boolean): void {
    if (visible === this.visible || this.destroyed) return;
    this.visible = visible;
    cancelAnimationFrame(this.frameHandle);
    if (visible) this.frameHandle = requestAnimationFrame((t) => this.frame(t));
  }

  /** Where the user pushes, or null; ignored unless the interaction parameter is on. */
  setInteraction(interaction: Interaction | null): void {
    if (this.values.interaction) this.simulation.setInteraction(interaction);
  }

  /**
   * Applies new values. Each one is checked against the schema: an invalid one is rejected (and
   * returned) while the others apply. A new scene starts from that scene's defaults, overridden by
   * the other values given in the same call.
   */
  setParams(changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]> {
    return this.serialise(async () => {
      const errors: ParamError[] = [];
      const accepted: Partial<ParamValues> = {};
      for (const [key, raw] of Object.entries(changes) as [ParamKey, unknown][]) {
        if (!(key in PARAMS)) {
          errors.push({ key, message: `unknown parameter "${key}"` });
          continue;
        }
        const checked = checkValue(key, raw);
        if (checked.ok) (accepted as Record<ParamKey, unknown>)[key] = checked.value;
        else errors.push(checked.error);
      }
      const next: ParamValues =
        accepted.scene !== undefined && accepted.scene !== this.values.scene
          ? { ...sceneDefaults(accepted.scene), ...keepPageValues(this.values), ...accepted }
          : { ...this.values, ...accepted };
      const keys = (Object.keys(next) as ParamKey[]).filter((k) => next[k] !== this.values[k]);
      if (keys.length > 0) await this.apply(next, keys);
      return errors;
    });
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    cancelAnimationFrame(this.frameHandle);
    this.simulation.destroy();
    this.renderer.destroy();
    this.profiler.destroy();
    this.context.unconfigure();
    this.events.clear();
  }

  private async apply(next: ParamValues, keys: ParamKey[]): Promise<void> {
    const effects = new Set(keys.map((k) => PARAMS[k].effect));
    const previous = this.values;
    this.values = next;
    if (keys.includes('paused')) this.running = !next.paused;
    if (keys.includes('sort')) await this.simulation.setSortMethod(next.sort);
    if (keys.includes('interaction')) await this.simulation.setInteractionEnabled(next.interaction);
    if (keys.includes('stats') && next.stats) await this.simulation.enableStats();
    if (effects.has('reset')) {
      this.setup = buildScene(next.scene, next);
      await this.simulation.setParameters(this.setup.params);
      this.simulation.setParticles(this.setup.positions);
      this.simTime = 0;
      this.lastFluidStats = null;
      if (previous.scene !== next.scene) this.camera.pose = scenePose(this.setup);
      this.events.emit('reset', { particles: this.simulation.particleCount });
    } else if (effects.has('physics')) {
      this.setup = { ...this.setup, params: buildScene(next.scene, next).params };
      await this.simulation.setParameters(this.setup.params);
    }
    await this.renderer.setSettings(renderSettings(next, this.setup));
    this.events.emit('change', { values: next, keys });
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

  private frame(now: number): void {
    if (this.destroyed || !this.visible) return;
    if (this.framesInFlight >= MAX_FRAMES_IN_FLIGHT) {
      this.frameHandle = requestAnimationFrame((t) => this.frame(t));
      return;
    }
    const frameMs = this.lastFrameTime > 0 ? now - this.lastFrameTime : 0;
    this.lastFrameTime = now;
    try {
      this.encodeFrame(frameMs);
    } catch (error) {
      this.events.emit('error', { message: `frame failed: ${error instanceof Error ? error.message : String(error)}`, error });
      return;
    }
    this.frameHandle = requestAnimationFrame((t) => this.frame(t));
  }

  private encodeFrame(frameMs: number): void {
    this.resizeToCanvas();
    const device = this.gpu.device;
    const encoder = device.createCommandEncoder({ label: 'frame' });
    const timed = this.values.stats;
    if (timed) this.profiler.begin();
    const steps = this.pendingSteps > 0 ? this.pendingSteps : this.running ? this.values.substeps : 0;
    this.pendingSteps = 0;
    // Only the first step of a frame is timed: the profiler has a fixed number of slots per frame.
    for (let s = 0; s < steps; s++) this.simulation.encodeStep(encoder, timed && s === 0 ? this.profiler : undefined);
    this.simTime += steps * this.setup.params.timeStep;
    if (timed) this.simulation.encodeStats(encoder);
    this.renderer.encode(
      encoder,
      this.context.getCurrentTexture().createView(),
      {
        particles: this.simulation.state,
        camera: this.camera.matrices(this.canvas.width / this.canvas.height),
        domain: this.setup.params.domain,
        restDensity: this.setup.params.restDensity,
      },
      timed ? this.profiler : undefined,
    );
    if (timed) this.profiler.resolve(encoder);
    device.queue.submit([encoder.finish()]);
    this.framesInFlight++;
    void device.queue.onSubmittedWorkDone().finally(() => this.framesInFlight--);
    if (timed) void this.report(frameMs, steps);
  }

  private async report(frameMs: number, steps: number): Promise<void> {
    const stepLabels = new Set(this.simulation.passLabels);
    const [timings, fluid] = await Promise.all([this.profiler.collect(), this.simulation.collectStats()]);
    if (this.destroyed) return;
    if (fluid) this.lastFluidStats = fluid;
    const sum = (filter: (t: PassTiming) => boolean) => (timings ? timings.filter(filter).reduce((s, t) => s + t.ms, 0) : null);
    const p = this.setup.params;
    const vmax = this.lastFluidStats?.maxSpeed;
    this.events.emit('stats', {
      fps: frameMs > 0 ? 1000 / frameMs : 0,
      frameMs,
      stepMs: steps > 0 ? sum((t) => stepLabels.has(t.label)) : null,
      renderMs: sum((t) => !stepLabels.has(t.label)),
      passes: timings ?? [],
      particles: this.simulation.particleCount,
      stepsPerFrame: steps,
      simTime: this.simTime,
      fluid: this.lastFluidStats,
      cfl: vmax !== undefined ? (p.timeStep * (Math.sqrt(p.stiffness) + vmax)) / p.smoothingRadius : null,
    });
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

/** Page-level values that survive a change of scene (the scene's physics defaults do not). */
function keepPageValues(v: ParamValues): Partial<ParamValues> {
  return { stats: v.stats, controls: v.controls, paused: v.paused, view: v.view, color: v.color, iterations: v.iterations, scale: v.scale, interaction: v.interaction };
}

function renderSettings(v: ParamValues, setup: SceneSetup): Partial<RenderSettings> {
  return {
    view: v.view,
    colorMode: v.color,
    smoothingIterations: v.iterations,
    particleRadius: v.radius * setup.params.particleSpacing,
    resolutionScale: v.scale,
    cullToFluid: v.cull,
    absorption: v.absorption,
    colorRange: v.color === 'density' ? 0.05 : Math.sqrt(2 * Math.abs(v.gravity) * (setup.scene.domain.max[1] - setup.scene.domain.min[1])) || 1,
  };
}
