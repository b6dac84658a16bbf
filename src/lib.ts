/**
 * The library build's entry (npm run build:lib → dist-lib/sph-fluid.js + .d.ts):
 * the programmatic API, the custom element, and the pieces for custom pipelines.
 */
export { createFluid, type CreateFluidOptions, type FluidHandle } from './app/api.ts';
export { SphFluidElement, defineSphFluid, ELEMENT_NAME, type SphFluidEventMap } from './app/element.ts';
export type { FrameStats, FluidAppEvents } from './app/app-events.ts';
export { PARAMS, PARAM_KEYS, schemaDefaults, describeRange, type ParamKey, type ParamValues } from './params/schema.ts';
export { parseParams, checkValue, toQueryString, type ParamError } from './params/validate.ts';
export { SCENES } from './scenes/catalog.ts';
export type { SceneDescriptor, SceneId } from './scenes/types.ts';
export { Simulation, type SortMethod } from './sim/simulation.ts';
export { Renderer } from './render/renderer.ts';
export type { RenderSettings } from './render/settings.ts';
export { acquireGpu, WebGpuUnavailableError } from './gpu/device.ts';
