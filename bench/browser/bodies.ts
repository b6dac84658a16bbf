/** In-page half of `npm run bench:bodies`: the checks of src/validation/bodies.ts on the page's GPU. */
import { acquireGpu } from '../../src/gpu/device.ts';
import * as checks from '../../src/validation/bodies.ts';

let device: GPUDevice | undefined;
const gpu = async () => (device ??= (await acquireGpu(navigator.gpu)).device);

export const floatingBox = async (o: Parameters<typeof checks.floatingBox>[1]) => checks.floatingBox(await gpu(), o);
export const heldBoxForce = async (o: Parameters<typeof checks.heldBoxForce>[1]) => checks.heldBoxForce(await gpu(), o);
export const momentumZeroGravity = async (o: Parameters<typeof checks.momentumZeroGravity>[1]) => checks.momentumZeroGravity(await gpu(), o);
export const insideCount = async (o: Parameters<typeof checks.insideCount>[1]) => checks.insideCount(await gpu(), o);
export const sinkingBall = async (o: Parameters<typeof checks.sinkingBall>[1]) => checks.sinkingBall(await gpu(), o);
export const stepCost = async (o: Parameters<typeof checks.stepCost>[1]) => checks.stepCost(await gpu(), o);
