/** A WebGPU error raised while building or running one named part (a pass, a pipeline). */
export class GpuStageError extends Error {
  constructor(
    readonly stage: string,
    readonly kind: GPUErrorFilter,
    message: string,
  ) {
    super(`${stage}: ${kind} error: ${message}`);
    this.name = 'GpuStageError';
  }
}

/**
 * Runs `body` inside validation, out-of-memory and internal error scopes and throws a GpuStageError
 * naming `stage` if any of them caught something. Use it around pipeline and buffer creation, so a
 * shader that fails to compile is reported with the pass it belongs to.
 */
export async function withErrorScopes<T>(device: GPUDevice, stage: string, body: () => T | Promise<T>): Promise<T> {
  const filters: GPUErrorFilter[] = ['validation', 'out-of-memory', 'internal'];
  for (const f of filters) device.pushErrorScope(f);
  let result: T;
  try {
    result = await body();
  } finally {
    // Scopes pop in reverse order of pushing: internal, out-of-memory, validation.
    const errors = await Promise.all([device.popErrorScope(), device.popErrorScope(), device.popErrorScope()]);
    const found = errors.map((e, i) => ({ e, kind: filters[filters.length - 1 - i] })).find(({ e }) => e !== null);
    if (found?.e) throw new GpuStageError(stage, found.kind, found.e.message);
  }
  return result;
}
