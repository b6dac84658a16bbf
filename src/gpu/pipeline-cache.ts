/**
 * GPU objects shared by everything on one device: several simulations and renderers on a page
 * (one per <sph-fluid>) compile each shader variant once. A pipeline is keyed by the full
 * descriptor that determines it; the objects a descriptor refers to (shader modules, bind group
 * and pipeline layouts) are made here too, so that equal descriptors give the same object and the
 * object stands in the key for its own descriptor.
 */
const pipelines = new WeakMap<GPUDevice, Map<string, Promise<unknown>>>();
const objects = new WeakMap<GPUDevice, Map<string, object>>();
/** The key each shared object was made from. */
const identities = new WeakMap<object, string>();

export function cachedPipeline<T>(device: GPUDevice, key: string, build: () => Promise<T>): Promise<T> {
  let cache = pipelines.get(device);
  if (!cache) pipelines.set(device, (cache = new Map()));
  let entry = cache.get(key) as Promise<T> | undefined;
  if (!entry) {
    entry = build();
    cache.set(key, entry);
    // A failed build is not cached: the next attempt reports the error again.
    entry.catch(() => cache!.delete(key));
  }
  return entry;
}

function sharedObject<T extends object>(device: GPUDevice, key: string, make: () => T): T {
  let cache = objects.get(device);
  if (!cache) objects.set(device, (cache = new Map()));
  let object = cache.get(key) as T | undefined;
  if (!object) {
    object = make();
    cache.set(key, object);
    identities.set(object, key);
  }
  return object;
}

export function cachedShaderModule(device: GPUDevice, code: string, label: string): GPUShaderModule {
  return sharedObject(device, `module:${code}`, () => device.createShaderModule({ label, code }));
}

export function cachedBindGroupLayout(device: GPUDevice, descriptor: GPUBindGroupLayoutDescriptor): GPUBindGroupLayout {
  return sharedObject(device, `bind group layout:${JSON.stringify(descriptor)}`, () => device.createBindGroupLayout(descriptor));
}

/** A pipeline layout of shared bind group layouts (one made elsewhere makes the layout unshared). */
export function cachedPipelineLayout(device: GPUDevice, descriptor: GPUPipelineLayoutDescriptor): GPUPipelineLayout {
  const key = descriptorKey(descriptor);
  return key === null ? device.createPipelineLayout(descriptor) : sharedObject(device, `pipeline layout:${key}`, () => device.createPipelineLayout(descriptor));
}

/**
 * The key of a descriptor: its JSON, with each shared object written as the key it was made from;
 * null when it refers to a GPU object that was not made here (such a pipeline is built unshared).
 */
export function descriptorKey(descriptor: object): string | null {
  let shareable = true;
  const key = JSON.stringify(descriptor, (_name, value: unknown) => {
    if (typeof value !== 'object' || value === null) return value;
    const identity = identities.get(value);
    if (identity !== undefined) return identity;
    if (value.constructor?.name.startsWith('GPU')) shareable = false;
    return value;
  });
  return shareable ? key : null;
}
