import { SOLVERS, type Solver } from '../../physics/solvers.ts';
import { ACCELERATION_TERMS, type AccelerationTerm } from '../../physics/pair-terms/index.ts';
import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { stagedBytes } from '../../gpu/readback.ts';
import type { StepFeatures } from '../features.ts';
import { INSPECTION } from '../uniforms.ts';
import { KernelVariants } from '../variants.ts';
import { forceTermFlags, type ForceTermFlags } from './forces.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';


const NOT_FOUND = 0xffffffff;
type Vec3 = [number, number, number];

// Inspection.accelerations holds ACCELERATION_TERMS in order (shaders/inspect.wgsl).
const ACCELERATION_SLOTS = INSPECTION.field('accelerations').components / 4;
if (ACCELERATION_TERMS.length > ACCELERATION_SLOTS)
  throw new Error(`the inspector holds ${ACCELERATION_SLOTS} accelerations (shaders/inspection.wgsl), the step has ${ACCELERATION_TERMS.length} terms`);

/** One particle's values in the last step (shaders/inspect.wgsl's Inspection), read back. */
export interface Inspection {
  readonly id: number;
  /** Its index after the sort: the slot the passes gave it. */
  readonly slot: number;
  /** The grid voxel it was sorted into, and the voxels searched on each side of it. */
  readonly voxel: Vec3;
  readonly searchRadius: number;
  readonly gridOrigin: Vec3;
  /** Edge of the grid's voxels [m]. */
  readonly cellSize: number;
  /** Smoothing radius h [m]. */
  readonly h: number;
  /** At the step's start [m], [m/s]. */
  readonly position: Vec3;
  readonly velocity: Vec3;
  /** [kg/m³] */
  readonly density: number;
  /** The equation of state's p [Pa] (WCSPH; null with DFSPH, whose pressure is the solves'). */
  readonly pressure: number | null;
  /** Each term's acceleration [m/s²]; DFSPH's pressure is what its two solves did over the step. */
  readonly accelerations: Readonly<Record<AccelerationTerm, Vec3>>;
  /** Neighbours within h the density pass found; more than `neighbours` holds where the list overflowed. */
  readonly neighbourCount: number;
  /** The neighbours' ids (and their slots), as listed; empty where the list overflowed. */
  readonly neighbours: readonly number[];
  readonly neighbourSlots: readonly number[];
  readonly solver: Solver;
}

/** Decodes the inspection buffer and its neighbour list; null when the particle was not found. */
export function decodeInspection(header: ArrayBuffer, neighbours: Uint32Array): Inspection | null {
  const view = new DataView(header);
  const at = (name: string) => INSPECTION.field(name).offset;
  const u = (name: string) => view.getUint32(at(name), true);
  const f = (name: string) => view.getFloat32(at(name), true);
  const v3At = (start: number, int = false): Vec3 => {
    const read = (k: number) => (int ? view.getInt32(start + 4 * k, true) : view.getFloat32(start + 4 * k, true));
    return [read(0), read(1), read(2)];
  };
  const v3 = (name: string, int = false): Vec3 => v3At(at(name), int);
  if (u('slot') === NOT_FOUND) return null;
  const listed = u('listed');
  const recorded = u('recorded');
  const overflowed = listed > recorded;
  const slots: number[] = [], ids: number[] = [];
  if (!overflowed)
    for (let k = 0; k < recorded; k++) {
      slots.push(neighbours[2 * k]);
      ids.push(neighbours[2 * k + 1]);
    }
  const solver = SOLVERS[u('solver')];
  return {
    id: u('id'),
    slot: u('slot'),
    voxel: v3('voxel', true),
    searchRadius: view.getInt32(at('searchRadius'), true),
    gridOrigin: v3('gridOrigin'),
    cellSize: f('cellSize'),
    h: f('h'),
    position: v3('position'),
    velocity: v3('velocity'),
    density: f('density'),
    pressure: solver === 'wcsph' ? f('pressure') : null,
    accelerations: Object.fromEntries(ACCELERATION_TERMS.map((term, k) => [term, v3At(at('accelerations') + 16 * k)])) as Record<AccelerationTerm, Vec3>,
    neighbourCount: listed,
    neighbours: ids,
    neighbourSlots: slots,
    solver,
  };
}

/**
 * The inspector's pass: after the last step of a frame (before the timestep pass, so the step's
 * dt is still in the step state), the force terms of one particle, by id, through the force pass's
 * own formulas (shaders/force-terms.wgsl), with its neighbour list. Built only while a particle is
 * inspected; the inspection and its staging copy are read back without waiting for the GPU.
 */
export class InspectPass implements SimStage {
  readonly label = 'inspect';
  /** The Inspection struct, then (slot, id) of up to `capacity` neighbours. */
  readonly buffer: GPUBuffer;
  readonly neighbours: GPUBuffer;
  private readonly staging: GPUBuffer;
  private readonly kernels: KernelVariants<ForceTermFlags & { PBF: boolean }>;
  private resources?: SimResources;
  private busy = false;

  private constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
    readonly capacity: number,
    searchRadius: number,
  ) {
    this.kernels = new KernelVariants(device, {
      label: 'inspect',
      shader: 'inspect',
      constants: { SEARCH_RADIUS: searchRadius },
    });
    this.buffer = registry.create({ label: 'inspection', size: INSPECTION.size, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST });
    this.neighbours = registry.create({ label: 'inspected neighbours', size: 8 * capacity, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    this.staging = registry.create({ label: 'inspection staging', size: INSPECTION.size + 8 * capacity, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  }

  /** capacity: the neighbour list's; searchRadius: voxels searched on each side. */
  static async create(device: GPUDevice, registry: BufferRegistry, features: StepFeatures, capacity: number, searchRadius: number): Promise<InspectPass> {
    const pass = new InspectPass(device, registry, capacity, searchRadius);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ ...forceTermFlags(f), PBF: f.solver === 'pbf' });
  }

  /** Inspects particle `id` from the next encode on (nothing is found until then). */
  select(id: number): void {
    const header = new Uint32Array(INSPECTION.size / 4);
    header[INSPECTION.field('id').offset / 4] = id;
    header[INSPECTION.field('slot').offset / 4] = NOT_FOUND;
    this.device.queue.writeBuffer(this.buffer, 0, header);
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    this.kernels.bind({ params: r.params, pairTerms: r.pairTerms, packedPositions: p.packedPositions, packedVelocities: p.packedVelocities, cellStart: r.grid.cellStart, currentVelocities: p.current.velocities, sortedIds: p.sorted.ids, state: r.stepState, neighbourList: p.neighbourList, inspection: this.buffer, inspectedNeighbours: this.neighbours, startVelocities: p.sorted.velocities });
    this.kernels.bindWalls(r.walls);
    this.kernels.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder): void {
    const r = this.resources!;
    computePass(encoder, this.label, undefined, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }

  /**
   * Encodes a copy of the inspection for a readback that does not stall the frame; submit, then
   * await the returned function. Null while the previous readback is still being read.
   */
  encodeReadback(encoder: GPUCommandEncoder): (() => Promise<Inspection | null>) | null {
    if (this.busy) return null;
    this.busy = true;
    encoder.copyBufferToBuffer(this.buffer, 0, this.staging, 0, INSPECTION.size);
    encoder.copyBufferToBuffer(this.neighbours, 0, this.staging, INSPECTION.size, this.neighbours.size);
    const staging = this.staging;
    return async () => {
      try {
        const bytes = await stagedBytes(staging);
        return decodeInspection(bytes.slice(0, INSPECTION.size), new Uint32Array(bytes, INSPECTION.size));
      } finally {
        this.busy = false;
      }
    };
  }

  destroy(): void {
    // A readback still in flight fails with an AbortError, as the simulation's snapshots do.
    for (const b of [this.buffer, this.neighbours, this.staging]) this.registry.destroy(b);
  }
}
