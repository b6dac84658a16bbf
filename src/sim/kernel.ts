import { bindBuffers, computeBindGroupLayout, createComputePipeline, dispatchThreads, type BindingKind } from '../gpu/compute.ts';
import { reflectBindings } from '../gpu/wgsl-bindings.ts';
import { cachedBindGroupLayout, cachedPipeline } from '../gpu/pipeline-cache.ts';
import { WORKGROUP_SIZE } from './constants.ts';
import { simShaderSource, type SimShaderName } from './shaders.ts';

/** A buffer for one binding: the whole buffer, or a window of it (a dynamic uniform's). */
export type BoundBuffer = GPUBuffer | { buffer: GPUBuffer; size: number };

/**
 * One compute pipeline (a shader entry point with its own bind group layout) and the bind groups
 * made for it. The passes in src/sim/passes are built from these; nothing here is created per frame.
 * The layout is the shader's own: group 0's bindings as the WGSL declares them
 * (src/gpu/wgsl-bindings.ts), and buffers are bound by those names. A kernel compiled with the
 * ghost walls also has group 1: the wall table; one compiled with bodies has group 2: the body
 * table and the boundary particles (bodyGroupLayout; group 1 is then empty where there are no ghost walls).
 */
export class ComputeKernel {
  private groups: GPUBindGroup[] = [];
  private wallsGroup?: GPUBindGroup;
  private bodiesGroup?: GPUBindGroup;
  private emptyGroup?: GPUBindGroup;

  private constructor(
    private readonly device: GPUDevice,
    readonly label: string,
    private readonly pipeline: GPUComputePipeline,
    private readonly layout: GPUBindGroupLayout,
    /** Group 0's binding names, in binding order. */
    private readonly bindingNames: readonly string[],
    private readonly wallsLayout: GPUBindGroupLayout | undefined,
    private readonly bodies: boolean,
  ) {}

  static async create(
    device: GPUDevice,
    options: {
      label: string;
      shader: SimShaderName;
      entryPoint?: string;
      /** Uniform bindings bound with a dynamic offset (the WGSL cannot say so). */
      dynamicOffsets?: readonly string[];
      constants?: Record<string, number>;
      /** Compile with the ghost-wall terms (shaders/ghost-walls.wgsl, bind group 1). */
      ghostWalls?: boolean;
      /** Compile with the bodies' terms (shaders/bodies.wgsl, bind group 2). */
      bodies?: boolean;
    },
  ): Promise<ComputeKernel> {
    const constants = { WORKGROUP_SIZE, ...options.constants };
    const ghostWalls = options.ghostWalls ?? false;
    const bodies = options.bodies ?? false;
    const code = simShaderSource(options.shader, { ghostWalls, bodies });
    const entryPoint = options.entryPoint ?? 'main';
    // The label names the variant, so a recorded frame shows which terms were compiled.
    const variant = Object.entries(constants)
      .filter(([k]) => k !== 'WORKGROUP_SIZE')
      .map(([k, v]) => `${k}=${v}`)
      .join(',');
    const label = variant ? `${options.label}[${variant}]` : options.label;
    const bindings = reflectBindings(code, 0, options.shader);
    const dynamic = new Set(options.dynamicOffsets ?? []);
    for (const name of dynamic) if (!bindings.some((b) => b.name === name && b.kind === 'uniform')) throw new Error(`${options.label}: ${name} is not a uniform binding of ${options.shader}.wgsl`);
    const kinds: BindingKind[] = bindings.map((b) => (dynamic.has(b.name) ? 'uniform-dynamic' : b.kind));
    const names = bindings.map((b) => b.name);
    const key = JSON.stringify([label, entryPoint, constants, kinds, code]);
    const { pipeline, layout, wallsLayout } = await cachedPipeline(device, key, async () => {
      const layout = computeBindGroupLayout(device, options.label, kinds);
      const wallsLayout = ghostWalls ? computeBindGroupLayout(device, `${options.label} walls`, ['uniform']) : undefined;
      const groups = wallsLayout ? [layout, wallsLayout] : [layout];
      if (bodies) groups.push(...(wallsLayout ? [] : [emptyGroupLayout(device)]), bodyGroupLayout(device));
      const pipeline = await createComputePipeline(device, {
        label,
        code,
        entryPoint,
        layout: device.createPipelineLayout({ label, bindGroupLayouts: groups }),
        constants,
      });
      return { pipeline, layout, wallsLayout };
    });
    return new ComputeKernel(device, label, pipeline, layout, names, wallsLayout, bodies);
  }

  /**
   * Replaces the kernel's bind groups (one per record of buffers by binding name), after buffers
   * were (re)built. Every binding of the shader needs its buffer, and no other name is accepted.
   */
  bind(...groups: Readonly<Record<string, BoundBuffer>>[]): void {
    this.groups = groups.map((group, i) => {
      const unknown = Object.keys(group).filter((name) => !this.bindingNames.includes(name));
      const missing = this.bindingNames.filter((name) => !(name in group));
      if (unknown.length > 0 || missing.length > 0)
        throw new Error(`${this.label}: ${[...missing.map((n) => `no buffer for binding ${n}`), ...unknown.map((n) => `${n} is not one of its bindings (${this.bindingNames.join(', ')})`)].join('; ')}`);
      return bindBuffers(this.device, `${this.label} #${i}`, this.layout, this.bindingNames.map((name) => group[name]));
    });
  }

  /** The wall table for a kernel compiled with the ghost walls (ignored otherwise). */
  bindWalls(table: GPUBuffer | undefined): void {
    if (this.wallsLayout && table) this.wallsGroup = bindBuffers(this.device, `${this.label} walls`, this.wallsLayout, [table]);
  }

  /** The bodies' group (RigidBodies.group) for a kernel compiled with bodies (ignored otherwise). */
  bindBodies(group: GPUBindGroup | undefined): void {
    if (this.bodies) this.bodiesGroup = group;
  }

  /** Dispatches `threads` threads with bind group `group` (and its dynamic offset, if it has one). */
  dispatch(pass: GPUComputePassEncoder, threads: number, group = 0, dynamicOffset?: number): void {
    if (threads <= 0) return;
    this.setUp(pass, group, dynamicOffset);
    dispatchThreads(pass, threads, WORKGROUP_SIZE, this.device.limits.maxComputeWorkgroupsPerDimension);
  }

  /** Dispatches the workgroups a GPU pass wrote at `offset` of `args` (x, y, z: u32). */
  dispatchIndirect(pass: GPUComputePassEncoder, args: GPUBuffer, offset: number, group = 0): void {
    this.setUp(pass, group);
    pass.dispatchWorkgroupsIndirect(args, offset);
  }

  private setUp(pass: GPUComputePassEncoder, group: number, dynamicOffset?: number): void {
    pass.setPipeline(this.pipeline);
    if (dynamicOffset === undefined) pass.setBindGroup(0, this.groups[group]);
    else pass.setBindGroup(0, this.groups[group], [dynamicOffset]);
    if (this.wallsLayout) {
      if (!this.wallsGroup) throw new Error(`${this.label}: compiled with ghost walls but no wall table is bound`);
      pass.setBindGroup(1, this.wallsGroup);
    }
    if (this.bodies) {
      if (!this.bodiesGroup) throw new Error(`${this.label}: compiled with bodies but no body table is bound`);
      if (!this.wallsLayout) pass.setBindGroup(1, (this.emptyGroup ??= this.device.createBindGroup({ label: `${this.label} no walls`, layout: emptyGroupLayout(this.device), entries: [] })));
      pass.setBindGroup(2, this.bodiesGroup);
    }
  }
}

/** Bind group 2 of a pass compiled with bodies (shaders/bodies.wgsl): the body table (uniform) and the boundary particles (a float texture). */
export function bodyGroupLayout(device: GPUDevice): GPUBindGroupLayout {
  return cachedBindGroupLayout(device, {
    label: 'bodies',
    entries: [
      { binding: 0, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'uniform' } },
      { binding: 1, visibility: GPUShaderStage.COMPUTE, texture: { sampleType: 'unfilterable-float' } },
    ],
  });
}

function emptyGroupLayout(device: GPUDevice): GPUBindGroupLayout {
  return cachedBindGroupLayout(device, { label: 'empty', entries: [] });
}
