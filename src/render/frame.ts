import type { GpuProfiler } from '../gpu/profiler.ts';
import type { GBuffer } from './gbuffer.ts';
import type { FlowPlan, FrameInputs, RenderFeatures, RenderSettings } from './renderer.ts';

/**
 * Everything the passes of one frame read, made once per frame by the Renderer: what to draw (the
 * simulation's buffers, the camera), how (the settings, the features they turn on, the flow's
 * plan) and where (the G-buffer, the shared uniforms and targets). Each pass takes what it needs.
 */
export interface RenderFrame {
  readonly encoder: GPUCommandEncoder;
  /** The image being drawn (a view of the texture given to Renderer.resize's size). */
  readonly output: GPUTextureView;
  readonly inputs: FrameInputs;
  readonly settings: Readonly<RenderSettings>;
  readonly features: RenderFeatures;
  readonly plan: FlowPlan;
  readonly gbuffer: GBuffer;
  /** RenderParams (shaders/render-common.wgsl) as a buffer, and as bind group 0 of the draw passes. */
  readonly uniforms: GPUBuffer;
  readonly uniformGroup: GPUBindGroup;
  /** The same parameters seen from the light, and the water's thickness along it (the floor's shadow). */
  readonly lightUniformGroup: GPUBindGroup;
  readonly lightThickness: GPUTexture;
  /** What the water refracts: the world behind it, drawn by the environment pass. */
  readonly environment: GPUTexture;
  /** The fluid's screen rectangle and the indirect dispatch sizes of the passes it bounds (the fluid-rect pass's). */
  readonly rect: GPUBuffer;
  readonly tiles: GPUBuffer;
  /** The depth the shade pass reads: the raw depth, then each smoothing pass's result. */
  smoothDepth: GPUTexture;
  readonly profiler?: GpuProfiler;
}

/** One pass of a frame: its label (pass lists, timestamps) and what it encodes. */
export interface RenderPass {
  readonly label: string;
  encode(frame: RenderFrame): void;
}
