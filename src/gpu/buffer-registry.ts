/**
 * Creates and destroys GPU buffers and keeps count of the live ones, so that rebuilding (a new
 * particle count, a new grid) can be checked not to leak: liveCount and liveBytes return to the
 * same values after every rebuild.
 */
export class BufferRegistry {
  private readonly live = new Map<GPUBuffer, number>();

  constructor(private readonly device: GPUDevice) {}

  create(descriptor: GPUBufferDescriptor): GPUBuffer {
    const buffer = this.device.createBuffer(descriptor);
    this.live.set(buffer, descriptor.size);
    return buffer;
  }

  /** A buffer initialised with `data` (its size rounded up to 4 bytes, as writeBuffer needs). */
  createWithData(label: string, data: ArrayBufferView | ArrayBuffer, usage: GPUBufferUsageFlags): GPUBuffer {
    const bytes = data instanceof ArrayBuffer ? new Uint8Array(data) : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const size = Math.max(4, Math.ceil(bytes.byteLength / 4) * 4);
    const buffer = this.create({ label, size, usage: usage | GPUBufferUsage.COPY_DST });
    this.device.queue.writeBuffer(buffer, 0, bytes);
    return buffer;
  }

  destroy(buffer: GPUBuffer | undefined): void {
    if (!buffer || !this.live.has(buffer)) return;
    this.live.delete(buffer);
    buffer.destroy();
  }

  destroyAll(): void {
    for (const buffer of this.live.keys()) buffer.destroy();
    this.live.clear();
  }

  get liveCount(): number {
    return this.live.size;
  }

  /** Labels of the live buffers (what a scene carries). */
  get liveLabels(): string[] {
    return [...this.live.keys()].map((b) => b.label);
  }

  /** Label and size of each live buffer. */
  get liveEntries(): { label: string; size: number }[] {
    return [...this.live.entries()].map(([b, size]) => ({ label: b.label, size }));
  }

  get liveBytes(): number {
    let sum = 0;
    for (const size of this.live.values()) sum += size;
    return sum;
  }
}
