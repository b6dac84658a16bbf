/**
 * Per-pass GPU timing with timestamp queries, read back asynchronously (never stalls a frame).
 *
 * Per frame: begin() → passTimestamps(label) for each pass (compute or render) → resolve(encoder)
 * before finishing the encoder → submit → collect(). collect() maps a readback buffer and resolves
 * to the frame's timings once the GPU has finished; while all readback buffers are still in flight,
 * the frame is not timed (timestampWrites come back undefined), so timing never waits.
 *
 * Without 'timestamp-query' (the device lacks it) every call is a no-op and collect() resolves to
 * null; callers fall back to whole-step timing (see timeSubmission).
 */
export interface PassTiming {
  readonly label: string;
  /** Sum over the frame's passes with this label [ms]. */
  readonly ms: number;
  /** How many passes had this label. */
  readonly count: number;
}

export class GpuProfiler {
  readonly enabled: boolean;
  private readonly querySet: GPUQuerySet | undefined;
  private readonly resolveBuffer: GPUBuffer | undefined;
  private readonly idle: GPUBuffer[] = [];
  private labels: string[] = [];
  private frameBuffer: GPUBuffer | undefined;
  /** Readback buffers being mapped (taken by collect(), back to idle when read). */
  private readonly mapping = new Set<GPUBuffer>();
  private destroyed = false;
  private recording = false;

  constructor(
    private readonly device: GPUDevice,
    private readonly maxPasses = 96,
    readbackBuffers = 3,
  ) {
    this.enabled = device.features.has('timestamp-query');
    if (!this.enabled) return;
    this.querySet = device.createQuerySet({ label: 'pass timestamps', type: 'timestamp', count: 2 * maxPasses });
    this.resolveBuffer = device.createBuffer({
      label: 'timestamp resolve',
      size: 16 * maxPasses,
      usage: GPUBufferUsage.QUERY_RESOLVE | GPUBufferUsage.COPY_SRC,
    });
    for (let i = 0; i < readbackBuffers; i++)
      this.idle.push(
        device.createBuffer({ label: 'timestamp readback', size: 16 * maxPasses, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST }),
      );
  }

  /** Starts timing a frame, if a readback buffer is free. */
  begin(): void {
    this.labels = [];
    this.frameBuffer = this.enabled ? this.idle.pop() : undefined;
    this.recording = this.frameBuffer !== undefined;
  }

  /** Timestamp writes for the next pass, or undefined when this frame is not timed or is full. */
  passTimestamps(label: string): GPUComputePassTimestampWrites | undefined {
    if (!this.recording || !this.querySet || this.labels.length >= this.maxPasses) return undefined;
    const index = this.labels.length;
    this.labels.push(label);
    return { querySet: this.querySet, beginningOfPassWriteIndex: 2 * index, endOfPassWriteIndex: 2 * index + 1 };
  }

  /** Records the resolve and copy into the frame's readback buffer; call before encoder.finish(). */
  resolve(encoder: GPUCommandEncoder): void {
    if (!this.recording || !this.querySet || !this.resolveBuffer || !this.frameBuffer || this.labels.length === 0) return;
    const count = 2 * this.labels.length;
    encoder.resolveQuerySet(this.querySet, 0, count, this.resolveBuffer, 0);
    encoder.copyBufferToBuffer(this.resolveBuffer, 0, this.frameBuffer, 0, 8 * count);
  }

  /** After submit: the frame's timings, once the GPU is done; null when the frame was not timed. */
  async collect(): Promise<PassTiming[] | null> {
    const buffer = this.frameBuffer;
    const labels = this.labels;
    this.frameBuffer = undefined;
    this.recording = false;
    if (!buffer) return null;
    if (labels.length === 0) {
      this.idle.push(buffer);
      return null;
    }
    this.mapping.add(buffer);
    try {
      await buffer.mapAsync(GPUMapMode.READ, 0, 16 * labels.length);
      const stamps = new BigUint64Array(buffer.getMappedRange(0, 16 * labels.length).slice(0));
      buffer.unmap();
      const byLabel = new Map<string, { ms: number; count: number }>();
      labels.forEach((label, i) => {
        const begin = stamps[2 * i];
        const end = stamps[2 * i + 1];
        // Timestamps are nanoseconds; a pass whose end precedes its begin (the spec allows a
        // meaningless pair on some hardware) counts as zero rather than as a huge number.
        const ms = end > begin ? Number(end - begin) / 1e6 : 0;
        const entry = byLabel.get(label) ?? { ms: 0, count: 0 };
        entry.ms += ms;
        entry.count += 1;
        byLabel.set(label, entry);
      });
      return [...byLabel].map(([label, { ms, count }]) => ({ label, ms, count }));
    } finally {
      this.mapping.delete(buffer);
      // A buffer whose map was still pending at destroy() must not come back to life.
      if (this.destroyed) buffer.destroy();
      else this.idle.push(buffer);
    }
  }

  /** Frees every buffer, those still being mapped included (their collect() then rejects with an AbortError). */
  destroy(): void {
    this.destroyed = true;
    this.querySet?.destroy();
    this.resolveBuffer?.destroy();
    for (const b of [...this.idle, ...this.mapping]) b.destroy();
    this.idle.length = 0;
    this.mapping.clear();
    this.frameBuffer?.destroy();
  }
}

/** Whole-submission wall time [ms], the fallback where timestamp queries are missing. */
export async function timeSubmission(device: GPUDevice, submit: () => void): Promise<number> {
  await device.queue.onSubmittedWorkDone();
  const start = performance.now();
  submit();
  await device.queue.onSubmittedWorkDone();
  return performance.now() - start;
}
