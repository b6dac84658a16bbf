import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { DerivedConstants } from '../../physics/parameters.ts';
import type { StepFeatures } from '../features.ts';
import { WALL_TABLE, packWallTable } from '../uniforms.ts';
import type { BoundarySource } from './boundary-source.ts';

/** A wall table of zeros, with a valid range (ghost walls compiled in at zero strength). */
function zeroWallTable(): ArrayBuffer {
  const table = new Float32Array(WALL_TABLE.size / 4);
  table[0] = 0;
  table[1] = 1;
  return table.buffer;
}

/**
 * The tank's walls as a boundary source: the slides' "virtual particles", a ghost lattice behind
 * each wall whose density and pressure a particle within h of the wall feels, tabulated by distance
 * (src/physics/walls.ts; shaders/ghost-walls.wgsl, bind group 1; its float64 twin is the same
 * table in src/reference/sph.ts). The table exists only while ghost walls are compiled in: a
 * reflecting-walls scene has none, and an unpruned one gets an all-zero table (ghost walls of zero
 * strength). The walls' contact (reflection, the piston) is every solver's integration
 * (shaders/wall-contact.wgsl) and needs no data of its own.
 */
export class TankWalls implements BoundarySource {
  readonly id = 'tank-walls';
  private table?: GPUBuffer;

  constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
  ) {}

  /** The wall table passes bind (SimResources.walls), while the step includes the walls. */
  get buffer(): GPUBuffer | undefined {
    return this.table;
  }

  included(features: StepFeatures): boolean {
    return features.ghostWalls;
  }

  write(features: StepFeatures, constants: DerivedConstants): boolean {
    if (this.included(features)) {
      const created = !this.table;
      this.table ??= this.registry.create({ label: 'wall table', size: WALL_TABLE.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      this.device.queue.writeBuffer(this.table, 0, constants.walls ? packWallTable(constants.walls) : zeroWallTable());
      return created;
    }
    if (!this.table) return false;
    this.destroy();
    return true;
  }

  destroy(): void {
    this.registry.destroy(this.table);
    this.table = undefined;
  }
}
