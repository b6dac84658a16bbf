/** `navigator.gpu` and the WebGPU globals from the `webgpu` package (Dawn), for code written for a page. */
export function installWebGpuGlobals(webgpu: typeof import('webgpu'), userAgent: string): void {
  Object.assign(globalThis, webgpu.globals);
  Object.defineProperty(globalThis, 'navigator', { value: { gpu: webgpu.create([]), userAgent }, configurable: true });
}
