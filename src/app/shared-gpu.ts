import { acquireGpu, type GpuContext } from '../gpu/device.ts';

/**
 * One GPU device for every simulation on the page (several custom elements share it, which costs
 * one adapter/device instead of one each). When the device is lost, the next call acquires a new
 * one, and every listener is told so it can offer a restart.
 */
let shared: Promise<GpuContext> | null = null;
const lostListeners = new Set<(message: string) => void>();

export function sharedGpu(): Promise<GpuContext> {
  if (!shared) {
    const pending = acquireGpu(typeof navigator !== 'undefined' ? navigator.gpu : undefined);
    shared = pending;
    pending.then(
      (gpu) => {
        // The app never destroys the shared device, so every loss, 'destroyed' included, came from
        // outside (the driver, the browser, a test) and is reported.
        void gpu.device.lost.then((info) => {
          if (shared === pending) shared = null;
          const message = `The GPU device was lost (${info.message || 'no reason given'}). This happens when the GPU driver resets or the tab was in the background for long.`;
          for (const listener of lostListeners) listener(message);
        });
        gpu.device.addEventListener('uncapturederror', (event) => {
          console.error(`WebGPU error: ${(event as GPUUncapturedErrorEvent).error.message}`);
        });
      },
      () => {
        if (shared === pending) shared = null;
      },
    );
  }
  return shared;
}

export function onDeviceLost(listener: (message: string) => void): () => void {
  lostListeners.add(listener);
  return () => lostListeners.delete(listener);
}
