import type { BufferRegistry } from '../gpu/buffer-registry.ts';

/**
 * GPU copies of the simulation's state by slot, for the stability guard (src/app/stability-guard.ts)
 * to put back after a blow-up: encoded into a frame's commands, so taking one costs no readback.
 * `sources` names what the state is: the particles, the clock, the bodies' states and table (it
 * changes when the particle count does: drop() then; or when bodies come or go: the slot is made anew).
 */
export class Checkpoints {
  private readonly slots = new Map<number, GPUBuffer[]>();

  constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
    private readonly sources: () => GPUBuffer[],
    /** Runs after a restore (the simulation's step state is part of what was put back). */
    private readonly afterRestore: () => void,
  ) {}

  /** Encodes a GPU copy of the whole state into checkpoint `slot`. */
  encode(encoder: GPUCommandEncoder, slot: number): void {
    const sources = this.sources();
    let copies = this.slots.get(slot);
    // What the state is may have changed since (bodies came or went): that slot is made anew.
    if (copies && !fits(copies, sources)) {
      for (const b of copies) this.registry.destroy(b);
      copies = undefined;
    }
    if (!copies) {
      copies = sources.map((b, i) => this.registry.create({ label: `checkpoint ${slot}.${i}`, size: b.size, usage: GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST }));
      this.slots.set(slot, copies);
    }
    sources.forEach((b, i) => encoder.copyBufferToBuffer(b, 0, copies[i], 0, b.size));
  }

  /** Puts the state of checkpoint `slot` back (false when there is none). */
  restore(slot: number): boolean {
    const copies = this.slots.get(slot);
    const sources = this.sources();
    if (!copies || !fits(copies, sources)) return false;
    const encoder = this.device.createCommandEncoder({ label: 'restore checkpoint' });
    sources.forEach((b, i) => encoder.copyBufferToBuffer(copies[i], 0, b, 0, b.size));
    this.device.queue.submit([encoder.finish()]);
    this.afterRestore();
    return true;
  }

  /** Forgets every checkpoint (new particles: the copies no longer fit, or no longer apply). */
  drop(): void {
    for (const copies of this.slots.values()) for (const b of copies) this.registry.destroy(b);
    this.slots.clear();
  }
}

/** Whether a slot's copies hold the state as it is now: one of each source's size, in order. */
function fits(copies: readonly GPUBuffer[], sources: readonly GPUBuffer[]): boolean {
  return copies.length === sources.length && copies.every((c, i) => c.size === sources[i].size);
}
