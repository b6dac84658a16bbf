/**
 * A frame-exact clip of the canvas as WebM: frame i shows the simulation at t0 + i/fps of its own
 * clock (within half a step) and carries exactly that timestamp, however long the GPU took for it.
 * A slow GPU thus records a smooth clip at the simulation's real speed, where a capture of the
 * screen (MediaRecorder) would record its stutter. The frames are encoded with WebCodecs'
 * VideoEncoder (VP9, else VP8 or AV1: whichever the browser encodes) and muxed into WebM by
 * mediabunny, a maintained muxer: WebM's EBML, cues and block timing are its job, not ours.
 *
 * Who draws is the caller's (RecordingTarget): the app's frame encoder (src/app/app-recording.ts)
 * or the headless shot's page (scripts/browser/shot.ts). A recording advances in calls of bounded
 * wall time (advance), so that a headless run reports progress between page calls.
 */
// Types only here: the muxer is loaded when the first clip starts (a page that never records never fetches it).
import type { BufferTarget, Output, VideoCodec, VideoSample, VideoSampleSource, WebMOutputFormat } from 'mediabunny';

/** What a recording asks for. */
export interface RecordOptions {
  /** Length of the clip in simulated (and played) seconds. */
  readonly seconds: number;
  /** Frames per second of the clip (default 30). */
  readonly fps?: number;
  /** Hears each frame as it is added. */
  readonly onProgress?: (progress: RecordingProgress) => void;
}

/** The limits of a recording's options, as messages state them. */
export const RECORD_LIMITS = { seconds: { min: 0.1, max: 600 }, fps: { min: 1, max: 120 } } as const;

/** The codecs tried, in order: VP9 is the best WebM codec every WebCodecs browser encodes in software. */
const CODECS: VideoCodec[] = ['vp9', 'vp8', 'av1'];

/** Where a recording stands. */
export interface RecordingProgress {
  /** Frames added so far, of `frames`. */
  readonly frame: number;
  readonly frames: number;
  /** The simulated time of the last frame added [s]. */
  readonly simTime: number;
  /** Its distance from the frame's own time, t − (t0 + i/fps) [s]: under one step. */
  readonly lag: number;
  readonly finished: boolean;
}

/** The simulation's clock: its time [s], the last step's dt and the most any step may take [s]. */
export interface RecordingClock {
  readonly time: number;
  readonly dt: number;
  readonly maxDt: number;
}

/** What a recording steps and draws with. */
export interface RecordingTarget {
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** Submits `steps` simulation steps. */
  step(steps: number): void;
  /** Draws the current state into the canvas, submitted in this task. */
  draw(): void;
  /** The clock after everything submitted so far (resolves once the GPU has done it). */
  clock(): Promise<RecordingClock>;
  /**
   * Resolves when steps and a draw may be encoded (not while the fluid is being filled anew), to
   * the fluid's generation: a new one means it was filled anew (a reset, a new scene) since.
   */
  ready?(): Promise<number>;
}

/** The options checked: each wrong one named with what it must be (a RangeError). */
export function checkRecordOptions(options: unknown): { seconds: number; fps: number } {
  if (typeof options !== 'object' || options === null) throw new TypeError(`record: options must be an object ({ seconds, fps }), got ${options === null ? 'null' : typeof options}`);
  const { seconds, fps = 30 } = options as { seconds?: unknown; fps?: unknown };
  const { seconds: s, fps: f } = RECORD_LIMITS;
  if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < s.min || seconds > s.max)
    throw new RangeError(`record: seconds must be a number in ${s.min} … ${s.max} (the clip's length in simulated seconds), got ${String(seconds)}`);
  if (typeof fps !== 'number' || !Number.isInteger(fps) || fps < f.min || fps > f.max) throw new RangeError(`record: fps must be a whole number in ${f.min} … ${f.max}, got ${String(fps)}`);
  return { seconds, fps };
}

/** Why this browser cannot record, or null when it can. */
export function recordingUnsupported(): string | null {
  if (typeof VideoEncoder !== 'function') return 'record: this browser has no WebCodecs VideoEncoder, which the recording needs (Chrome and Edge 94+, Safari 16.4+, Firefox 130+)';
  return null;
}

/** The number of frames of a clip: one per 1/fps of its length, the first at its start. */
export function clipFrames(seconds: number, fps: number): number {
  return Math.max(1, Math.round(seconds * fps));
}

/**
 * Steps to run towards the next frame, whose time is `target`: none when the clock is within half
 * a step of it, else as many of the largest dt as the gap holds (at least one), so that no round
 * passes the frame's time by more than one step. A fixed dt lands on it in one round (the ε
 * absorbs the clock's float32 rounding); an adaptive dt below its maximum needs more rounds.
 */
export function stepsToReach(clock: RecordingClock, target: number): number {
  if (clock.time >= target - 0.5 * clock.dt) return 0;
  return Math.max(1, Math.floor((target - clock.time) / clock.maxDt + 1e-3));
}

export class VideoRecording {
  private frame = 0;
  private simTime: number;
  /** The fluid's generation the clip follows (RecordingTarget.ready). */
  private generation?: number;

  private constructor(
    private readonly target: RecordingTarget,
    private readonly output: Output<WebMOutputFormat, BufferTarget>,
    private readonly source: VideoSampleSource,
    /** Captures the canvas as it is now as the frame at `timestamp` [s]. */
    private readonly sampleOf: (timestamp: number) => VideoSample,
    private readonly fps: number,
    private readonly frames: number,
    /** The simulated time of the clip's first frame [s] (moved when the fluid is filled anew mid-clip). */
    private origin: number,
    private clockNow: RecordingClock,
    private readonly onProgress?: (progress: RecordingProgress) => void,
  ) {
    this.simTime = origin;
  }

  /** Checks the options, picks the codec and opens the file; the clip starts at the current state. */
  static async start(target: RecordingTarget, options: RecordOptions): Promise<VideoRecording> {
    const { seconds, fps } = checkRecordOptions(options);
    const unsupported = recordingUnsupported();
    if (unsupported) throw new Error(unsupported);
    const { width, height } = target.canvas;
    const { BufferTarget, Output, VideoSample, VideoSampleSource, WebMOutputFormat, getFirstEncodableVideoCodec } = await import('mediabunny');
    const codec = await getFirstEncodableVideoCodec(CODECS, { width, height });
    if (!codec) throw new Error(`record: this browser encodes none of ${CODECS.join(', ')} at ${width}×${height}, so no WebM can be made`);
    const output = new Output({ format: new WebMOutputFormat(), target: new BufferTarget() });
    // About 0.1 bit a pixel per frame (at least 0.5 Mbit/s): the tiles' edges stay sharp behind the water.
    const source = new VideoSampleSource({ codec, bitrate: Math.max(500_000, Math.round(0.1 * width * height * fps)) });
    output.addVideoTrack(source, { frameRate: fps });
    await output.start();
    const clock = await target.clock();
    const sampleOf = (timestamp: number) => new VideoSample(target.canvas, { timestamp, duration: 1 / fps });
    return new VideoRecording(target, output, source, sampleOf, fps, clipFrames(seconds, fps), clock.time, clock, options.onProgress);
  }

  get progress(): RecordingProgress {
    const lag = this.frame > 0 ? this.simTime - this.origin - (this.frame - 1) / this.fps : 0;
    return { frame: this.frame, frames: this.frames, simTime: this.simTime, lag, finished: this.frame >= this.frames };
  }

  /**
   * Adds frames for at most `wallSeconds` (whole frames; at least one). Each frame's steps run in
   * rounds until the clock is at its time; it is then drawn and captured in one task, so that the
   * captured image is the one just drawn.
   */
  async advance(wallSeconds = Infinity): Promise<RecordingProgress> {
    const until = performance.now() + 1000 * wallSeconds;
    do {
      if (this.progress.finished) break;
      const timestamp = this.frame / this.fps;
      for (;;) {
        await this.follow(timestamp);
        const steps = stepsToReach(this.clockNow, this.origin + timestamp);
        if (steps === 0) break;
        const before = this.clockNow.time;
        this.target.step(steps);
        this.clockNow = await this.target.clock();
        // A clock that went back was filled anew meanwhile: follow() takes it up on the next round.
        if (this.clockNow.time === before) throw new Error(`record: the simulated time does not advance (t = ${before} s after ${steps} more steps): the time step is 0 or the state is not finite`);
      }
      // Nothing may come between the draw and the capture: both in this task.
      this.target.draw();
      const sample = this.sampleOf(timestamp);
      await this.source.add(sample);
      sample.close();
      this.frame++;
      this.simTime = this.clockNow.time;
      this.onProgress?.(this.progress);
    } while (performance.now() < until);
    return this.progress;
  }

  /**
   * Waits until steps may be encoded; where the fluid was filled anew since (a reset, a new scene),
   * the clip goes on from its clock: the frame at `timestamp` is its present state.
   */
  private async follow(timestamp: number): Promise<void> {
    const generation = await this.target.ready?.();
    if (generation === undefined || generation === this.generation) return;
    const first = this.generation === undefined;
    this.generation = generation;
    if (first) return;
    this.clockNow = await this.target.clock();
    this.origin = this.clockNow.time - timestamp;
  }

  /** Ends the file (every frame must have been added) and returns it as WebM. */
  async finish(): Promise<Blob> {
    if (!this.progress.finished) throw new Error(`record: the clip has ${this.frame} of its ${this.frames} frames; advance() until it is finished`);
    await this.output.finalize();
    const buffer = this.output.target.buffer;
    if (!buffer) throw new Error('record: the muxer returned no file');
    return new Blob([buffer], { type: 'video/webm' });
  }

  /** Drops the clip (an error, or the user stopped it). */
  async cancel(): Promise<void> {
    await this.output.cancel();
  }
}
