/**
 * One GPU step in Node, through Dawn (the `webgpu` package) on SwiftShader, compared with the
 * float64 reference by the same fixture the browser test uses. No browser, no page: the
 * simulation modules as they are. Prints the errors as one JSON line (run by
 * tests/browser/node-dawn.test.ts).
 */
import { ensureVulkanEnvironment, installNodeWebGpu } from '../../bench/lib/node-webgpu.ts';

ensureVulkanEnvironment(false);
const runtime = await installNodeWebGpu();
const { oneStepErrors } = (await import('../browser/fixtures/gpu-step.ts')) as typeof import('../browser/fixtures/gpu-step.ts');
const errors = await oneStepErrors({ initialSpeed: 0.1, wallModel: 'ghost', artificialViscosity: 0.05 });
console.log(JSON.stringify({ runtime, errors }));
process.exit(0);
