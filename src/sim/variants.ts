import { ComputeKernel, type BoundBuffer } from './kernel.ts';
import type { SimShaderName } from './shaders.ts';

/**
 * One kernel compiled in several variants (override constants switching terms on or off); each
 * variant is compiled the first time it is selected, and every compiled one is kept bound.
 */
export class KernelVariants<Flags extends Record<string, boolean>> {
  private readonly kernels = new Map<string, ComputeKernel>();
  private current?: ComputeKernel;
  private buffers?: Readonly<Record<string, BoundBuffer>>[];
  private walls?: GPUBuffer;
  private bodies?: GPUBindGroup;

  constructor(
    private readonly device: GPUDevice,
    private readonly options: { label: string; shader: SimShaderName; entryPoint?: string; dynamicOffsets?: readonly string[]; constants?: Record<string, number> },
  ) {}

  /** Makes `flags`' variant the current one (compiling it if new). */
  async select(flags: Flags): Promise<void> {
    const key = JSON.stringify(flags);
    let kernel = this.kernels.get(key);
    if (!kernel) {
      const constants: Record<string, number> = { ...this.options.constants };
      for (const [name, on] of Object.entries(flags)) constants[name] = on ? 1 : 0;
      kernel = await ComputeKernel.create(this.device, { ...this.options, constants, ghostWalls: flags.GHOST_WALLS === true, bodies: flags.BODIES === true });
      if (this.buffers) kernel.bind(...this.buffers);
      kernel.bindWalls(this.walls);
      kernel.bindBodies(this.bodies);
      this.kernels.set(key, kernel);
    }
    this.current = kernel;
  }

  /** Buffers by binding name (ComputeKernel.bind), one record per bind group. */
  bind(...buffers: Readonly<Record<string, BoundBuffer>>[]): void {
    this.buffers = buffers;
    for (const kernel of this.kernels.values()) kernel.bind(...buffers);
  }

  /** The wall table for the variants compiled with ghost walls. */
  bindWalls(table: GPUBuffer | undefined): void {
    this.walls = table;
    for (const kernel of this.kernels.values()) kernel.bindWalls(table);
  }

  /** The bodies' group (RigidBodies.group) for the variants compiled with bodies. */
  bindBodies(group: GPUBindGroup | undefined): void {
    this.bodies = group;
    for (const kernel of this.kernels.values()) kernel.bindBodies(group);
  }

  /** The label of the variant in use (it names its constants). */
  get currentLabel(): string | undefined {
    return this.current?.label;
  }

  dispatch(pass: GPUComputePassEncoder, threads: number, group = 0): void {
    this.selected.dispatch(pass, threads, group);
  }

  dispatchIndirect(pass: GPUComputePassEncoder, args: GPUBuffer, offset: number, group = 0): void {
    this.selected.dispatchIndirect(pass, args, offset, group);
  }

  private get selected(): ComputeKernel {
    if (!this.current) throw new Error(`${this.options.label}: no variant selected`);
    return this.current;
  }
}
