import type { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { StepFeatures } from './features.ts';
import { InspectPass, type Inspection } from './passes/inspect.ts';
import type { SimResources } from './stage.ts';
import { neighbourCapacity } from './uniforms.ts';

export type { Inspection };

/**
 * The particle inspector's side of the simulation: which particle is inspected, and its pass,
 * which exists only while one is (src/sim/passes/inspect.ts). The simulation encodes the pass in a
 * frame's last step, before the clock moves, so its values are that step's.
 */
export class ParticleInspection {
  private inspector?: InspectPass;
  private inspectedId: number | null = null;

  constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
    private readonly cellsPerH: 1 | 2 | 3,
  ) {}

  /** The particle inspected now, or null. */
  get id(): number | null {
    return this.inspectedId;
  }

  /** The pass, while a particle is inspected. */
  get pass(): InspectPass | undefined {
    return this.inspector;
  }

  /**
   * Inspects particle `id` (its index in the initial fill, which follows it through every sort) of
   * `count`, or stops inspecting (null). The pass is made again when the neighbour list's capacity
   * (the `neighbourStride`) is not the one it was made for.
   */
  async select(id: number | null, count: number, neighbourStride: number, features: StepFeatures, resources: SimResources): Promise<void> {
    if (id === null) {
      this.drop();
      return;
    }
    if (!Number.isInteger(id) || id < 0 || id >= count)
      throw new RangeError(`there is no particle ${id} to inspect: the ids run from 0 to ${(count - 1).toLocaleString('en')}`);
    const capacity = neighbourCapacity(neighbourStride);
    if (this.inspector?.capacity !== capacity) {
      const pass = await InspectPass.create(this.device, this.registry, features, capacity, this.cellsPerH);
      this.inspector?.destroy();
      this.inspector = pass;
      pass.bind(resources);
    }
    this.inspector.select(id);
    this.inspectedId = id;
  }

  /** Whether the pass no longer fits the neighbour list (a new h/spacing): select the particle again. */
  outgrown(neighbourStride: number): boolean {
    return this.inspectedId !== null && this.inspector?.capacity !== neighbourCapacity(neighbourStride);
  }

  /** New particles, `count` of them: the inspected particle is found again after the first step, or dropped if it is gone. */
  refill(count: number): void {
    if (this.inspectedId === null) return;
    if (this.inspectedId < count) this.inspector?.select(this.inspectedId);
    else this.drop();
  }

  /** The inspection's readback (see InspectPass.encodeReadback); null when nothing is inspected or one is pending. */
  encodeReadback(encoder: GPUCommandEncoder): (() => Promise<Inspection | null>) | null {
    return this.inspector?.encodeReadback(encoder) ?? null;
  }

  drop(): void {
    this.inspector?.destroy();
    this.inspector = undefined;
    this.inspectedId = null;
  }
}
