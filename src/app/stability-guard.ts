/**
 * Restores the last good state when the simulation blows up. Every `interval` frames the state is
 * copied on the GPU into one of two checkpoint slots, in the same frame whose statistics are being
 * reduced; when those statistics come back without NaN/Inf, that slot becomes the good one. When a
 * frame's statistics report NaN/Inf, the good slot is put back (the caller then lowers dt). The
 * flags are computed on the GPU and read asynchronously: nothing waits.
 */
export class StabilityGuard {
  private good: number | null = null;
  private pending: { slot: number; frame: number } | null = null;
  private lastCheckpointFrame = -Infinity;

  constructor(private readonly interval = 30) {}

  /** Whether this frame (whose stats are being encoded) should also take a checkpoint, and into which slot. */
  checkpointSlot(frame: number): number | null {
    if (this.pending || frame - this.lastCheckpointFrame < this.interval) return null;
    const slot = this.good === 0 ? 1 : 0;
    this.pending = { slot, frame };
    this.lastCheckpointFrame = frame;
    return slot;
  }

  /**
   * A frame's statistics came back. Returns the slot to restore when they show NaN/Inf (or null when
   * there is none yet: the caller resets), otherwise undefined.
   */
  report(frame: number, nonFinite: boolean): number | null | undefined {
    if (nonFinite) {
      this.pending = null;
      return this.good;
    }
    if (this.pending && this.pending.frame === frame) {
      this.good = this.pending.slot;
      this.pending = null;
    }
    return undefined;
  }

  /** After a reset or a rebuild: no checkpoint is valid any more. */
  clear(): void {
    this.good = null;
    this.pending = null;
    this.lastCheckpointFrame = -Infinity;
  }
}
