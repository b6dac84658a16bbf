/**
 * WebGPU adapter and device acquisition, DOM-free: it takes a `GPU` object, which is
 * `navigator.gpu` in a page and the `webgpu` package's object under Node (Dawn).
 */

/** Why no device could be had, in words a user can act on. */
export class WebGpuUnavailableError extends Error {
  constructor(
    readonly reason: 'no-webgpu' | 'no-adapter' | 'device-failed',
    message: string,
  ) {
    super(message);
    this.name = 'WebGpuUnavailableError';
  }
}

/** The browsers that have WebGPU, as the messages name them. */
export const WEBGPU_BROWSERS = 'Use Chrome or Edge 113 or newer, Firefox 141 or newer on Windows, or Safari 26 or newer';

export const NO_WEBGPU_HELP =
  `This browser does not expose WebGPU (navigator.gpu is missing). ${WEBGPU_BROWSERS}; on Linux, Chrome needs ` +
  '--enable-unsafe-webgpu --enable-features=Vulkan (or chrome://flags/#enable-unsafe-webgpu). ' +
  'WebGPU also needs a secure context: https:// or http://localhost.';

/** Optional features the simulation and renderer use when the adapter has them. */
const WANTED_FEATURES: GPUFeatureName[] = ['timestamp-query', 'shader-f16', 'subgroups', 'float32-filterable'];

/** Limits raised to what the adapter allows: particle buffers are sized from these. */
const RAISED_LIMITS = [
  'maxStorageBufferBindingSize',
  'maxBufferSize',
  'maxStorageBuffersPerShaderStage',
  'maxComputeWorkgroupStorageSize',
  'maxComputeInvocationsPerWorkgroup',
  'maxComputeWorkgroupSizeX',
  'maxComputeWorkgroupsPerDimension',
] as const;

export interface AdapterDescription {
  readonly vendor: string;
  readonly architecture: string;
  readonly device: string;
  readonly description: string;
  readonly isFallbackAdapter: boolean;
  readonly features: string[];
  readonly limits: Record<string, number>;
}

export interface GpuContext {
  readonly adapter: GPUAdapter;
  readonly device: GPUDevice;
  readonly adapterDescription: AdapterDescription;
  readonly hasTimestamps: boolean;
}

export function describeAdapter(adapter: GPUAdapter): AdapterDescription {
  const info = adapter.info;
  const limits: Record<string, number> = {};
  for (const key of RAISED_LIMITS) limits[key] = adapter.limits[key];
  limits.maxComputeWorkgroupSizeY = adapter.limits.maxComputeWorkgroupSizeY;
  limits.maxTextureDimension2D = adapter.limits.maxTextureDimension2D;
  return {
    vendor: info.vendor,
    architecture: info.architecture,
    device: info.device,
    description: info.description,
    isFallbackAdapter: (info as GPUAdapterInfo & { isFallbackAdapter?: boolean }).isFallbackAdapter ?? false,
    features: [...adapter.features].sort(),
    limits,
  };
}

/** One line naming the adapter, for the page, logs and results files. */
export function adapterLabel(d: AdapterDescription): string {
  const parts = [d.vendor, d.architecture, d.device, d.description].filter((s) => s && s.length > 0);
  return parts.length > 0 ? [...new Set(parts)].join(' / ') : 'unknown adapter';
}

export async function acquireGpu(
  gpu: GPU | undefined,
  options: { powerPreference?: GPUPowerPreference } = {},
): Promise<GpuContext> {
  if (!gpu) throw new WebGpuUnavailableError('no-webgpu', NO_WEBGPU_HELP);
  const adapter = await gpu.requestAdapter({ powerPreference: options.powerPreference ?? 'high-performance' });
  if (!adapter)
    throw new WebGpuUnavailableError(
      'no-adapter',
      'WebGPU is present but no GPU adapter is available (the GPU may be blocklisted or its driver missing). ' +
        'Check chrome://gpu, update the graphics driver, or try another browser.',
    );
  const requiredFeatures = WANTED_FEATURES.filter((f) => adapter.features.has(f));
  const requiredLimits: Record<string, number> = {};
  for (const key of RAISED_LIMITS) requiredLimits[key] = adapter.limits[key];
  let device: GPUDevice;
  try {
    device = await adapter.requestDevice({ requiredFeatures, requiredLimits, label: 'sph-fluid' });
  } catch (error) {
    throw new WebGpuUnavailableError(
      'device-failed',
      `The GPU adapter refused to create a device: ${error instanceof Error ? error.message : String(error)}`,
    );
  }
  return {
    adapter,
    device,
    adapterDescription: describeAdapter(adapter),
    hasTimestamps: device.features.has('timestamp-query'),
  };
}
