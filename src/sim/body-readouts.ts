import { stagedBytes } from '../gpu/readback.ts';
import type { BodyResources } from './boundaries/bodies.ts';
import { BODY, BODY_TABLE_BYTES } from './uniforms.ts';
import { decodeStepState, type StepStateReadback } from './step-state.ts';

/** One body as the GPU has it after the last step (shaders/body-shapes.wgsl, Body). */
export interface BodyReadback {
  readonly position: [number, number, number];
  readonly orientation: [number, number, number, number];
  readonly velocity: [number, number, number];
  readonly angularVelocity: [number, number, number];
  readonly angularMomentum: [number, number, number];
  /** The fluid's force and torque on it in the last step [N], [N m]. */
  readonly force: [number, number, number];
  readonly torque: [number, number, number];
  /** [kg]; 0 for a fixed body. */
  readonly mass: number;
  readonly contacts: number;
}

/** The body table's bytes (BodyTable: a vec4u header, then the bodies) as plain data. */
export function decodeBodyTable(table: ArrayBuffer): BodyReadback[] {
  const count = new Uint32Array(table, 0, 1)[0];
  const view = new DataView(table);
  const list: BodyReadback[] = [];
  for (let k = 0; k < count; k++) {
    const base = 16 + k * BODY.size;
    const f = (name: string, n: number) => Array.from({ length: n }, (_, i) => view.getFloat32(base + BODY.field(name).offset + 4 * i, true));
    list.push({
      position: f('position', 3) as [number, number, number],
      orientation: f('orientation', 4) as [number, number, number, number],
      velocity: f('velocity', 3) as [number, number, number],
      angularVelocity: f('angularVelocity', 3) as [number, number, number],
      angularMomentum: f('angularMomentum', 3) as [number, number, number],
      force: f('force', 3) as [number, number, number],
      torque: f('torque', 3) as [number, number, number],
      mass: f('mass', 1)[0],
      contacts: view.getUint32(base + BODY.field('contacts').offset, true),
    });
  }
  return list;
}

/**
 * The bodies' table read back without stalling (the live force figure): encoded after a frame's
 * steps into a small staging buffer, read once the GPU is done; none while one is being read.
 */
export class BodyReadouts {
  private staging?: GPUBuffer;
  private busy = false;

  constructor(private readonly create: (descriptor: GPUBufferDescriptor) => GPUBuffer) {}

  /** Encodes the copy of the bodies' table and of the step state beside it (the reading's clock). */
  encode(encoder: GPUCommandEncoder, bodies: BodyResources, stepState: GPUBuffer): (() => Promise<{ bodies: BodyReadback[]; step: StepStateReadback }>) | null {
    if (this.busy) return null;
    this.staging ??= this.create({ label: 'body readout', size: BODY_TABLE_BYTES + stepState.size, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const staging = this.staging;
    encoder.copyBufferToBuffer(bodies.states, 0, staging, 0, BODY_TABLE_BYTES);
    encoder.copyBufferToBuffer(stepState, 0, staging, BODY_TABLE_BYTES, stepState.size);
    this.busy = true;
    return async () => {
      try {
        const bytes = await stagedBytes(staging);
        return { bodies: decodeBodyTable(bytes.slice(0, BODY_TABLE_BYTES)), step: decodeStepState(bytes.slice(BODY_TABLE_BYTES)) };
      } finally {
        this.busy = false;
      }
    };
  }
}
