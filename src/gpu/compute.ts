import { GpuStageError } from './errors.ts';
import { cachedBindGroupLayout, cachedPipeline, cachedShaderModule, descriptorKey } from './pipeline-cache.ts';

/**
 * Compiles one compute pipeline and reports a failure with the name of the pass it belongs to and
 * the compiler's messages (line:column), so a broken shader says where it is broken. The same
 * descriptor on the same device gives the same pipeline (src/gpu/pipeline-cache.ts), compiled once.
 */
export async function createComputePipeline(
  device: GPUDevice,
  options: {
    label: string;
    code: string;
    entryPoint: string;
    layout: GPUPipelineLayout;
    constants?: Record<string, number>;
  },
): Promise<GPUComputePipeline> {
  const module = cachedShaderModule(device, options.code, options.label);
  const descriptor: GPUComputePipelineDescriptor = {
    label: `${options.label}:${options.entryPoint}`,
    layout: options.layout,
    compute: { module, entryPoint: options.entryPoint, constants: options.constants },
  };
  return shared(device, 'compute', descriptor, async () => {
    try {
      return await device.createComputePipelineAsync(descriptor);
    } catch (error) {
      throw await compileFailure(options.label, module, error);
    }
  });
}

/** Render-pipeline counterpart of createComputePipeline: `build` gets the compiled module. */
export async function createRenderPipeline(
  device: GPUDevice,
  label: string,
  code: string,
  build: (module: GPUShaderModule) => GPURenderPipelineDescriptor,
): Promise<GPURenderPipeline> {
  const module = cachedShaderModule(device, code, label);
  const descriptor: GPURenderPipelineDescriptor = { label, ...build(module) };
  return shared(device, 'render', descriptor, async () => {
    try {
      return await device.createRenderPipelineAsync(descriptor);
    } catch (error) {
      throw await compileFailure(label, module, error);
    }
  });
}

/** A pipeline from the device's cache when its descriptor has a key, else built on its own. */
function shared<T>(device: GPUDevice, kind: string, descriptor: object, build: () => Promise<T>): Promise<T> {
  const key = descriptorKey(descriptor);
  return key === null ? build() : cachedPipeline(device, `${kind}:${key}`, build);
}

async function compileFailure(label: string, module: GPUShaderModule, error: unknown): Promise<GpuStageError> {
  const info = await module.getCompilationInfo();
  const messages = info.messages
    .filter((m) => m.type === 'error')
    .map((m) => `  ${m.lineNum}:${m.linePos} ${m.message}`)
    .join('\n');
  const reason = error instanceof Error ? error.message : String(error);
  return new GpuStageError(label, 'validation', messages ? `${reason}\n${messages}` : reason);
}

export type BindingKind = 'uniform' | 'uniform-dynamic' | 'read-only-storage' | 'storage';

/** A compute-stage bind group layout whose binding i has kind kinds[i]. */
export function computeBindGroupLayout(device: GPUDevice, label: string, kinds: readonly BindingKind[]): GPUBindGroupLayout {
  return cachedBindGroupLayout(device, {
    label,
    entries: kinds.map((kind, binding) => ({
      binding,
      visibility: GPUShaderStage.COMPUTE,
      buffer:
        kind === 'uniform'
          ? { type: 'uniform' }
          : kind === 'uniform-dynamic'
            ? { type: 'uniform', hasDynamicOffset: true }
            : { type: kind },
    })),
  });
}

/** A bind group whose binding i is buffers[i] (whole buffer, or a size-limited window for dynamic uniforms). */
export function bindBuffers(
  device: GPUDevice,
  label: string,
  layout: GPUBindGroupLayout,
  buffers: readonly (GPUBuffer | { buffer: GPUBuffer; size: number })[],
): GPUBindGroup {
  return device.createBindGroup({
    label,
    layout,
    entries: buffers.map((b, binding) => ({ binding, resource: 'buffer' in b ? { buffer: b.buffer, size: b.size } : { buffer: b } })),
  });
}

/**
 * Dispatches enough workgroups for `threads` threads, folding into 2-D when one dimension would
 * exceed maxComputeWorkgroupsPerDimension (shaders recover the linear index with threadIndex()).
 */
export function dispatchThreads(pass: GPUComputePassEncoder, threads: number, workgroupSize: number, maxPerDimension: number): void {
  if (threads <= 0) return;
  const groups = Math.ceil(threads / workgroupSize);
  if (groups <= maxPerDimension) pass.dispatchWorkgroups(groups);
  else pass.dispatchWorkgroups(maxPerDimension, Math.ceil(groups / maxPerDimension));
}
