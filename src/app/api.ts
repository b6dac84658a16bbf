import type { ParamKey, ParamValues } from '../params/schema.ts';
import { parseParams, type ParamError } from '../params/validate.ts';
import type { FluidApp } from './fluid-app.ts';
import type { FluidAppEvents, FrameStats } from './app-events.ts';
import { describeStartFailure, idleChangeNotes, launchApp, resolveValues } from './launch.ts';
import { attachPointer } from './pointer.ts';
import { exportParticles } from './particle-export.ts';
import type { ParticleFileFormat } from './particle-files.ts';
import type { RecordOptions } from './video-recording.ts';

export interface CreateFluidOptions {
  /** Parameter values (the same names and checks as the URL parameters), or a query string. */
  params?: Partial<Record<ParamKey, unknown>> | string;
  /** Attach mouse/touch input (push, orbit, zoom) to the canvas. Default true. */
  pointer?: boolean;
}

/** The handle createFluid returns. */
export interface FluidHandle {
  play(): void;
  pause(): void;
  /** Advances exactly `count` steps in the next frame (also while paused). */
  step(count?: number): void;
  /** Runs the next pass of the step in the next frame, pausing first (the 'pass' event names it). */
  stepPass(): void;
  reset(): Promise<void>;
  /** Applies values; resolves to the rejected ones (each names the parameter and its range). */
  setParams(changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]>;
  readonly params: Readonly<ParamValues>;
  readonly isRunning: boolean;
  /** Subscribes to 'stats', 'change', 'error', 'reset', 'pass' or 'inspection'; returns an unsubscribe function. */
  on<K extends keyof FluidAppEvents>(event: K, listener: (payload: FluidAppEvents[K]) => void): () => void;
  /**
   * The particles of the current step as a file (PLY binary, CSV, or VTK PolyData for ParaView):
   * position, velocity, density, pressure and id of each (src/app/particle-files.ts).
   */
  export(format: ParticleFileFormat): Promise<Blob>;
  /**
   * A WebM clip of `seconds` simulated seconds from now at `fps` (default 30), frame-exact: frame i
   * shows t0 + i/fps however long the GPU took for it (src/app/video-recording.ts).
   */
  record(options: RecordOptions): Promise<Blob>;
  /**
   * The live validation's readings since the last reset (front, column height; pressure error;
   * bodies' loads: as the scene has them) as CSV, '' before the first (src/app/live-series.ts).
   */
  seriesCsv(): string;
  /** Stops the frame loop and frees every GPU buffer and texture of this instance. */
  destroy(): void;
  /** Live GPU buffers of this instance (0 after destroy). */
  readonly liveBuffers: number;
  /** The values that were rejected at start (e.g. a bad option). */
  readonly startErrors: readonly ParamError[];
  /** The underlying app (advanced use). */
  readonly app: FluidApp;
}

/** What a value is, in words for a message: null, an array, an element's tag, or its type. */
function described(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof Element !== 'undefined' && value instanceof Element) return `a <${value.tagName.toLowerCase()}> element`;
  return typeof value;
}

/** The message for a canvas or options argument createFluid cannot use, or null. */
function wrongArgument(canvas: unknown, options: unknown): string | null {
  if (typeof HTMLCanvasElement === 'undefined' || !(canvas instanceof HTMLCanvasElement))
    return `createFluid: the first argument must be a <canvas> element (HTMLCanvasElement) to draw into, got ${described(canvas)}`;
  if (options !== undefined && (typeof options !== 'object' || options === null || Array.isArray(options)))
    return `createFluid: options must be an object ({ params, pointer }) or left out, got ${described(options)}`;
  return null;
}

/**
 * Starts a simulation in `canvas`. Rejects with a message a user can act on when WebGPU is missing,
 * the device cannot hold the particle count, or a pass fails to build. Several calls on one page
 * share one GPU device.
 */
export async function createFluid(canvas: HTMLCanvasElement, options: CreateFluidOptions = {}): Promise<FluidHandle> {
  // Plain JavaScript has no types to stop a wrong argument: each is named before anything uses it.
  const wrong = wrongArgument(canvas, options);
  if (wrong) {
    console.error(wrong);
    throw new TypeError(wrong);
  }
  const p: unknown = options.params;
  if (p !== undefined && typeof p !== 'string' && (typeof p !== 'object' || p === null || Array.isArray(p))) {
    const message = `createFluid: options.params must be an object of parameter values or a query string, got ${Array.isArray(p) ? 'an array' : p === null ? 'null' : typeof p} (${String(p)})`;
    console.error(message);
    throw new TypeError(message);
  }
  const given = typeof options.params === 'string' ? parseParams(new URLSearchParams(options.params)) : { values: options.params ?? {}, errors: [], notes: [] };
  const resolved = resolveValues([given.values]);
  const { values, errors } = resolved;
  const notes = [...given.notes, ...resolved.notes];
  const startErrors = [...given.errors, ...errors];
  for (const e of startErrors) console.warn(e.message);
  for (const note of notes) console.info(note);
  let app: FluidApp;
  try {
    app = await launchApp(canvas, values);
  } catch (error) {
    const message = describeStartFailure(error, values);
    console.error(message);
    throw new Error(message, { cause: error });
  }
  const detach = options.pointer === false ? () => undefined : attachPointer(canvas, app);
  let destroyed = false;
  return {
    play: () => app.play(),
    pause: () => app.pause(),
    step: (count = 1) => app.step(count),
    stepPass: () => app.stepPass(),
    export: (format) => exportParticles(app.simulation, app.params, format),
    record: (recording) => app.record(recording),
    seriesCsv: () => app.series.csv(),
    reset: () => app.reset(),
    setParams: async (changes) => {
      const errors = await app.setParams(changes);
      for (const note of idleChangeNotes(changes, errors, app.params)) console.info(note);
      return errors;
    },
    get params() {
      return app.params;
    },
    get isRunning() {
      return app.isRunning;
    },
    on: (event, listener) => app.events.on(event, listener),
    destroy() {
      if (destroyed) return;
      destroyed = true;
      detach();
      app.destroy();
    },
    get liveBuffers() {
      return app.simulation.buffers.liveCount + app.renderer.buffers.liveCount;
    },
    startErrors,
    app,
  };
}

export type { FrameStats };
