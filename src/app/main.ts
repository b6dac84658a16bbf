import { acquireGpu, adapterLabel } from '../gpu/device.ts';

const status = document.getElementById('status');

acquireGpu(navigator.gpu).then(
  (gpu) => {
    const text = `WebGPU adapter: ${adapterLabel(gpu.adapterDescription)}`;
    console.info(text);
    if (status) status.textContent = text;
  },
  (error: unknown) => {
    const text = error instanceof Error ? error.message : String(error);
    console.error(text);
    if (status) status.textContent = text;
  },
);
