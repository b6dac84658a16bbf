/**
 * Pipelines shared by everything on one device: several simulations on a page (one per
 * <sph-fluid>) compile each shader variant once. Keyed by the full descriptor that determines the
 * pipeline (label, shader code, entry point, constants, layout description).
 */
const caches = new WeakMap<GPUDevice, Map<string, Promise<unknown>>>();

export function cachedPipeline<T>(device: GPUDevice, key: string, build: () => Promise<T>): Promise<T> {
  let cache = caches.get(device);
  if (!cache) caches.set(device, (cache = new Map()));
  let entry = cache.get(key) as Promise<T> | undefined;
  if (!entry) {
    entry = build();
    cache.set(key, entry);
    // A failed build is not cached: the next attempt reports the error again.
    entry.catch(() => cache!.delete(key));
  }
  return entry;
}
