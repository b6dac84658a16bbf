import { cachedBindGroupLayout } from '../gpu/pipeline-cache.ts';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../gpu/profiler.ts';
import type { Box } from '../physics/vec.ts';
import type { CameraMatrices } from './camera.ts';
import { GBuffer } from './gbuffer.ts';
import { CurvatureFlowPass } from './passes/curvature-flow.ts';
import { EnvironmentPass, ENVIRONMENT_FORMAT } from './passes/environment.ts';
import { FlowResamplePass } from './passes/flow-resample.ts';
import { FluidRectPass } from './passes/fluid-rect.ts';
import { NarrowRangePass } from './passes/narrow-range.ts';
import { ShadePass, type ViewMode } from './passes/shade.ts';
import { readsParticleAttribute, SpheresPass, type ColorMode } from './passes/spheres.ts';
import { InspectorPass } from './passes/inspector.ts';
import { GridPass, type GridSource } from './passes/grid.ts';
import { DensitySlicePass, type SliceSource } from './passes/density-slice.ts';
import type { ParticleSource } from './types.ts';
import type { RenderFrame, RenderPass } from './frame.ts';
import { RENDER_PARAMS } from './uniforms.ts';

/** How the raw depth is smoothed: curvature flow (van der Laan et al. 2009) or the narrow-range filter (Truong & Yuksel 2018). */
export type SmoothingMethod = 'curvature-flow' | 'narrow-range';

export interface RenderSettings {
  view: ViewMode;
  colorMode: ColorMode;
  smoothing: SmoothingMethod;
  /** Curvature-flow iterations, 0-100. */
  smoothingIterations: number;
  /** Impostor radius [m]. */
  particleRadius: number;
  /** Render resolution / output resolution, (0, 1]. */
  resolutionScale: number;
  /** Restrict the screen passes to the fluid's screen rectangle. */
  cullToFluid: boolean;
  /** Thickness absorption [1/m]; 0 skips the shadow's light-thickness pass. */
  absorption: number;
  /** Speed [m/s] or density deviation (fraction) at the top of the colour map. */
  colorRange: number;
  /** Draw the tank: its edges, and in the final view its walls as glass. */
  showTank: boolean;
  /** Isolated and fast particles drawn white as spray (final view). */
  spray: boolean;
  /** Draw the occupied voxels of the simulation's grid over the view. */
  grid: boolean;
  /** Draw the SPH density on the plane through the middle of the tank over the view. */
  slice: boolean;
  /** Draw the inspected particle's overlay (its neighbours, support sphere, voxels, accelerations). */
  inspect: boolean;
  /**
   * Leave out the passes the settings do not need (default true): no shadow pass without
   * absorption, no curvature flow at 0 iterations or in views that do not show it. False encodes
   * them at zero strength (absorption 0, flow step 0) — to measure the saving, and to test that it
   * changes nothing else.
   */
  prune: boolean;
  /**
   * The particle radius, in pixels of the curvature flow's grid, at which `smoothingIterations`
   * steps apply as given. Larger particles on screen: the flow runs on a coarser grid where they
   * span this many pixels (flow-resample.wgsl); smaller ones: proportionally fewer steps (a step
   * smooths a fixed area of pixels, so steps scale with the radius squared). Either way the
   * smoothing is the same fraction of a particle at any particle count, zoom or resolution.
   */
  flowRadiusPixels: number;
}

export const DEFAULT_RENDER_SETTINGS: RenderSettings = {
  view: 'final',
  colorMode: 'uniform',
  smoothing: 'curvature-flow',
  smoothingIterations: 30,
  particleRadius: 0.002,
  resolutionScale: 1,
  cullToFluid: true,
  absorption: 120,
  colorRange: 1,
  showTank: true,
  spray: true,
  grid: false,
  slice: false,
  inspect: false,
  prune: true,
  flowRadiusPixels: 3,
};

/** Curvature-flow iterations an unpruned frame runs when the settings ask for none (at step 0). */
const UNPRUNED_ITERATIONS = 30;

/** What a frame shows: the particles, the camera, the tank. */
export interface FrameInputs {
  readonly particles: ParticleSource;
  readonly camera: CameraMatrices;
  readonly domain: Box;
  readonly restDensity: number;
  /** Edge of the simulation grid's voxels [m] (the voxel colour mode). */
  readonly voxelSize: number;
  /** k [m²/s²] and p0 [Pa] of the equation of state (the pressure colour mode, WCSPH). */
  readonly stiffness: number;
  readonly restPressure: number;
  /** The grid's voxel offsets (the occupied-voxel overlay); undefined while they are incomplete. */
  readonly grid?: GridSource;
  /** What the density slice sums; undefined while the positions are not in the offsets' order. */
  readonly slice?: SliceSource;
}

/** How the curvature flow runs in a frame: its grid relative to the G-buffer (≤ 1) and its steps. */
export interface FlowPlan {
  readonly scale: number;
  readonly iterations: number;
}

/**
 * The flow's grid and steps for a particle of `radiusPixels` G-buffer pixels: a grid on which it
 * spans `target` pixels when it is larger, else the G-buffer with (radius / target)² of the steps.
 */
export function flowPlan(iterations: number, radiusPixels: number, target: number): FlowPlan {
  if (iterations <= 0) return { scale: 1, iterations: 0 };
  if (radiusPixels > target) return { scale: target / radiusPixels, iterations };
  return { scale: 1, iterations: Math.max(1, Math.round(iterations * (radiusPixels / target) ** 2)) };
}

/** What a frame of these settings draws: the passes it encodes (the others are left out), and the flow's iterations. */
export interface RenderFeatures {
  /** The thickness pass (the final view refracts by it even where nothing is absorbed). */
  readonly thickness: boolean;
  /** The curvature flow. */
  readonly flow: boolean;
  readonly iterations: number;
  readonly narrowRange: boolean;
  /** The world the final view refracts (sky, floor, glass walls). */
  readonly environment: boolean;
  /** The water's shadow on the floor (its thickness seen from the light). */
  readonly shadow: boolean;
  /** Isolated and fast particles drawn as spray. */
  readonly spray: boolean;
  readonly slice: boolean;
  readonly grid: boolean;
  readonly inspector: boolean;
  /** The spheres read a per-particle attribute for their colour (a second vertex buffer). */
  readonly perParticleColor: boolean;
}

/**
 * The one rule for what a frame draws (the renderer encodes by it, src/scenes/features.ts and the
 * pass-list tests read it). The environment (sky, floor, glass) is what the final view refracts;
 * the floor's shadow is the light's path through the water, absorbed as the view's is, so it
 * needs absorption too.
 */
export function renderFeatures(s: RenderSettings): RenderFeatures {
  const perParticleColor = readsParticleAttribute(s.colorMode);
  const inspector = s.inspect;
  const grid = s.grid;
  const slice = s.slice;
  const environment = s.view === 'final';
  const spray = environment && s.spray;
  const smoothedView = s.view === 'final' || s.view === 'smoothed-depth' || s.view === 'normals';
  const narrowRange = s.smoothing === 'narrow-range' && smoothedView;
  if (!s.prune) {
    const flow = !narrowRange;
    return { thickness: true, flow, iterations: flow ? Math.max(s.smoothingIterations, UNPRUNED_ITERATIONS) : 0, narrowRange, environment, shadow: environment, spray, slice, grid, inspector, perParticleColor };
  }
  const flow = s.smoothing === 'curvature-flow' && s.smoothingIterations > 0 && smoothedView;
  return {
    // The final view refracts by the thickness even where nothing is absorbed.
    thickness: s.view === 'final' || s.view === 'thickness',
    flow,
    iterations: flow ? s.smoothingIterations : 0,
    narrowRange,
    environment,
    shadow: environment && s.absorption > 0,
    spray,
    slice,
    grid,
    inspector,
    perParticleColor,
  };
}

/** Side of the square light-thickness map (the floor's shadow): it is smooth, so small. */
const LIGHT_MAP_SIZE = 256;
/** Towards the sun, in the world: above, to the side and in front. */
const WORLD_LIGHT = vec3.normalize(vec3.create(), [0.35, 1.0, 0.45]);

/**
 * Screen-space fluid rendering (van der Laan et al. 2009) of the simulation's particle buffers,
 * which it only reads: fluid-rect → spheres (G-buffer) → thickness → curvature-flow → shade.
 */
export class Renderer {
  readonly buffers: BufferRegistry;
  private readonly uniforms: GPUBuffer;
  private readonly uniformGroup: GPUBindGroup;
  /** The same parameters seen from the light (orthographic), for the light-thickness splats. */
  private readonly lightUniforms: GPUBuffer;
  private readonly lightUniformGroup: GPUBindGroup;
  private readonly lightThickness: GPUTexture;
  private environmentTexture?: GPUTexture;
  private gbuffer?: GBuffer;
  private outputWidth = 0;
  private outputHeight = 0;
  private settings: RenderSettings;
  private smoothed?: GPUTexture;
  /** The density slice, built the first time it is shown. */
  private slicePass?: DensitySlicePass;
  /** The occupied-voxel overlay, built the first time it is shown. */
  private gridPass?: GridPass;
  /** The inspector's overlay, built the first time a particle is inspected. */
  private inspector?: InspectorPass;
  /** The flow's grid and steps of the last frame (before the first: the G-buffer's grid). */
  private plan: FlowPlan = { scale: 1, iterations: 0 };

  private constructor(
    private readonly device: GPUDevice,
    private readonly spheres: SpheresPass,
    private readonly rect: FluidRectPass,
    private readonly flow: CurvatureFlowPass,
    private readonly resample: FlowResamplePass,
    private readonly narrowRange: NarrowRangePass,
    private readonly environment: EnvironmentPass,
    private readonly shade: ShadePass,
    uniforms: GPUBuffer,
    private readonly uniformLayout: GPUBindGroupLayout,
    private readonly format: GPUTextureFormat,
    registry: BufferRegistry,
    settings: RenderSettings,
  ) {
    this.buffers = registry;
    this.uniforms = uniforms;
    this.uniformGroup = device.createBindGroup({ label: 'render params', layout: uniformLayout, entries: [{ binding: 0, resource: { buffer: uniforms } }] });
    this.lightUniforms = registry.create({ label: 'render params (light)', size: RENDER_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.lightUniformGroup = device.createBindGroup({ label: 'render params (light)', layout: uniformLayout, entries: [{ binding: 0, resource: { buffer: this.lightUniforms } }] });
    this.lightThickness = device.createTexture({
      label: 'light thickness',
      size: [LIGHT_MAP_SIZE, LIGHT_MAP_SIZE],
      format: GBuffer.THICKNESS_FORMAT,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
    });
    this.settings = settings;
  }

  static async create(device: GPUDevice, format: GPUTextureFormat, settings: Partial<RenderSettings> = {}): Promise<Renderer> {
    const registry = new BufferRegistry(device);
    const uniforms = registry.create({ label: 'render params', size: RENDER_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const uniformLayout = cachedBindGroupLayout(device, {
      label: 'render params',
      entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } }],
    });
    const [spheres, rect, flow, resample, narrowRange, environment, shade] = await Promise.all([
      SpheresPass.create(device, uniformLayout),
      FluidRectPass.create(device, registry, uniforms),
      CurvatureFlowPass.create(device),
      FlowResamplePass.create(device),
      NarrowRangePass.create(device),
      EnvironmentPass.create(device),
      ShadePass.create(device, format),
    ]);
    const renderer = new Renderer(device, spheres, rect, flow, resample, narrowRange, environment, shade, uniforms, uniformLayout, format, registry, { ...DEFAULT_RENDER_SETTINGS, ...settings });
    await renderer.setSettings(renderer.settings);
    return renderer;
  }

  get current(): Readonly<RenderSettings> {
    return this.settings;
  }

  /**
   * A frame's passes in order, each with the features that turn it on: the one list both
   * `encode` and `passLabels` read. The overlays are built the first time they are shown.
   */
  private stages(): { readonly pass: RenderPass | undefined; readonly on: (n: RenderFeatures, coarse: boolean) => boolean }[] {
    return [
      { pass: this.rect, on: () => true },
      { pass: this.spheres, on: () => true },
      { pass: this.spheres.thickness, on: (n) => n.thickness },
      { pass: this.spheres.lightThickness, on: (n) => n.shadow },
      { pass: this.resample.downsample, on: (_, coarse) => coarse },
      { pass: this.flow, on: (n) => n.flow },
      { pass: this.resample.upsample, on: (_, coarse) => coarse },
      { pass: this.narrowRange, on: (n) => n.narrowRange },
      { pass: this.environment, on: (n) => n.environment },
      { pass: this.shade, on: () => true },
      { pass: this.shade.spray, on: (n) => n.spray },
      { pass: this.slicePass, on: (n) => n.slice },
      { pass: this.gridPass, on: (n) => n.grid },
      { pass: this.inspector, on: (n) => n.inspector },
    ];
  }

  /** The passes a frame of these features and this flow plan encodes, in order. */
  private framePasses(n: RenderFeatures, plan: FlowPlan): RenderPass[] {
    const coarse = n.flow && plan.iterations > 0 && plan.scale < 1;
    return this.stages().flatMap(({ pass, on }) => (pass && on(n, coarse) ? [pass] : []));
  }

  /** Labels of the passes a frame encodes with the current settings, in order. */
  get passLabels(): string[] {
    return this.framePasses(renderFeatures(this.settings), this.plan).map((pass) => pass.label);
  }

  /** New settings; builds the pipelines a new view or colour mode needs (once each). */
  async setSettings(settings: Partial<RenderSettings>): Promise<void> {
    const next = { ...this.settings, ...settings };
    if (!(next.smoothingIterations >= 0 && next.smoothingIterations <= 100 && Number.isInteger(next.smoothingIterations)))
      throw new RangeError(`smoothing iterations must be a whole number in 0-100, got ${next.smoothingIterations}`);
    if (!(next.resolutionScale > 0 && next.resolutionScale <= 1)) throw new RangeError(`resolution scale must be in (0, 1], got ${next.resolutionScale}`);
    await Promise.all([this.spheres.prepare(next.colorMode), this.shade.prepare(next.view), next.inspect ? this.prepareInspector() : undefined, next.grid ? this.prepareGrid() : undefined, next.slice ? this.prepareSlice() : undefined]);
    const rescale = next.resolutionScale !== this.settings.resolutionScale;
    this.settings = next;
    if (rescale && this.outputWidth > 0) this.resize(this.outputWidth, this.outputHeight);
  }

  private async prepareSlice(): Promise<void> {
    this.slicePass ??= await DensitySlicePass.create(this.device, this.buffers, this.format, this.uniformLayout);
  }

  private async prepareGrid(): Promise<void> {
    this.gridPass ??= await GridPass.create(this.device, this.buffers, this.format, this.uniformLayout);
  }

  private async prepareInspector(): Promise<void> {
    this.inspector ??= await InspectorPass.create(this.device, this.format, this.uniformLayout);
  }

  /** Output size in pixels; the G-buffer follows at the resolution scale. */
  resize(width: number, height: number): void {
    const w = Math.max(1, Math.round(width * this.settings.resolutionScale));
    const h = Math.max(1, Math.round(height * this.settings.resolutionScale));
    this.outputWidth = width;
    this.outputHeight = height;
    if (this.environmentTexture?.width !== width || this.environmentTexture.height !== height) {
      this.environmentTexture?.destroy();
      this.environmentTexture = this.device.createTexture({
        label: 'environment',
        size: [width, height],
        format: ENVIRONMENT_FORMAT,
        usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_SRC,
      });
    }
    if (this.gbuffer && this.gbuffer.width === w && this.gbuffer.height === h) return;
    this.gbuffer?.destroy();
    this.gbuffer = new GBuffer(this.device, w, h);
    this.flow.bind(this.gbuffer, this.uniforms, this.rect.rect);
    this.resample.bind(this.gbuffer, this.uniforms, this.rect.rect);
    this.narrowRange.bind(this.gbuffer, this.uniforms, this.rect.rect);
  }

  get gbufferSize(): [number, number] {
    return this.gbuffer ? [this.gbuffer.width, this.gbuffer.height] : [0, 0];
  }

  /** Encodes one frame into `output` (a view of a texture of the size given to resize()). */
  encode(encoder: GPUCommandEncoder, output: GPUTextureView, frame: FrameInputs, profiler?: GpuProfiler): void {
    const g = this.gbuffer;
    if (!g) throw new Error('Renderer.resize() must be called before the first frame');
    const s = this.settings;
    const n = renderFeatures(s);
    // An unpruned frame's flow at zero strength stays on the G-buffer's grid (resampling is not zero strength).
    this.plan = s.smoothingIterations > 0 ? flowPlan(n.iterations, this.particleRadiusPixels(frame, g), s.flowRadiusPixels) : { scale: 1, iterations: n.iterations };
    this.writeUniforms(frame, g);
    const passFrame: RenderFrame = {
      encoder,
      output,
      inputs: frame,
      settings: s,
      features: n,
      plan: this.plan,
      gbuffer: g,
      uniforms: this.uniforms,
      uniformGroup: this.uniformGroup,
      lightUniformGroup: this.lightUniformGroup,
      lightThickness: this.lightThickness,
      environment: this.environmentTexture!,
      rect: this.rect.rect,
      tiles: this.rect.tiles,
      smoothDepth: g.rawDepth,
      profiler,
    };
    for (const pass of this.framePasses(n, this.plan)) pass.encode(passFrame);
    this.smoothed = passFrame.smoothDepth;
  }

  /**
   * The linear view depth the last submitted frame drew at G-buffer pixel (x, y), or null where no
   * particle was (the pointer's push picks the fluid's surface with it). One texel, read back
   * asynchronously after the frames already queued.
   */
  async readDepthAt(x: number, y: number): Promise<number | null> {
    const g = this.gbuffer;
    if (!g) return null;
    const origin = { x: Math.min(g.width - 1, Math.max(0, Math.floor(x))), y: Math.min(g.height - 1, Math.max(0, Math.floor(y))) };
    const buffer = this.device.createBuffer({ label: 'depth pick', size: 4, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const encoder = this.device.createCommandEncoder({ label: 'depth pick' });
    encoder.copyTextureToBuffer({ texture: g.rawDepth, origin }, { buffer }, { width: 1, height: 1 });
    this.device.queue.submit([encoder.finish()]);
    try {
      await buffer.mapAsync(GPUMapMode.READ);
      const depth = new Float32Array(buffer.getMappedRange())[0];
      buffer.unmap();
      return depth > 0 ? depth : null;
    } finally {
      buffer.destroy();
    }
  }

  /** The G-buffer textures, for tests that read them back. */
  get textures(): GBuffer | undefined {
    return this.gbuffer;
  }

  /** The depth the last frame shaded with (after its curvature-flow iterations). */
  get smoothedDepth(): GPUTexture | undefined {
    return this.smoothed;
  }

  /** What the last final frame drew behind the water (tests read it back). */
  get environmentImage(): GPUTexture | undefined {
    return this.environmentTexture;
  }

  destroy(): void {
    this.gbuffer?.destroy();
    this.gbuffer = undefined;
    this.environmentTexture?.destroy();
    this.environmentTexture = undefined;
    this.lightThickness.destroy();
    this.buffers.destroyAll();
  }

  /** The flow's grid and steps of the last frame. */
  get lastFlowPlan(): FlowPlan {
    return this.plan;
  }

  /** A particle's radius in G-buffer pixels at the depth of the tank's centre. */
  private particleRadiusPixels(frame: FrameInputs, g: GBuffer): number {
    const { min, max } = frame.domain;
    const centre = vec4.transformMat4(vec4.create(), [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2, 1], frame.camera.view);
    const depth = Math.max(-centre[2], frame.camera.near);
    // projection[5] = cot(fov/2): a length l at depth z spans l · cot(fov/2) / z of half the height.
    return (this.settings.particleRadius * frame.camera.projection[5] * g.height) / (2 * depth);
  }

  private writeUniforms(frame: FrameInputs, g: GBuffer): void {
    const s = this.settings;
    const c = frame.camera;
    // The light, fixed in the world, as a view-space direction (w = 0).
    const world = vec4.transformMat4(vec4.create(), [WORLD_LIGHT[0], WORLD_LIGHT[1], WORLD_LIGHT[2], 0], c.view);
    const light = vec3.normalize(vec3.create(), [world[0], world[1], world[2]]);
    const inverseView = mat4.invert(mat4.create(), c.view);
    if (!inverseView) throw new Error('the view matrix is singular');
    const lightCamera = lightView(frame.domain);
    const values = {
        view: c.view,
        projection: c.projection,
        inverseProjection: c.inverseProjection,
        viewProjection: c.viewProjection,
        lightDirection: light,
        particleRadius: s.particleRadius,
        thicknessScale: 3,
        absorption: s.absorption,
        neighbourStride: frame.particles.neighbourStride,
        stiffness: frame.stiffness,
        backgroundTop: [0.86, 0.9, 0.95],
        depthThreshold: 4 * s.particleRadius,
        backgroundBottom: [0.32, 0.36, 0.42],
        // Zero strength where an unpruned frame runs a flow nobody asked for.
        flowStep: s.smoothingIterations > 0 ? 0.9 : 0,
        particleColor: [0.25, 0.55, 0.95],
        colorRange: s.colorRange,
        gbufferSize: [g.width, g.height],
        outputSize: [this.outputWidth, this.outputHeight],
        restDensity: frame.restDensity,
        cullToFluid: s.cullToFluid ? 1 : 0,
        flowSize: [Math.max(1, Math.round(g.width * this.plan.scale)), Math.max(1, Math.round(g.height * this.plan.scale))],
        domainMin: frame.domain.min,
        voxelSize: frame.voxelSize,
        domainMax: frame.domain.max,
        particleCount: frame.particles.count,
        inverseView,
        lightViewProjection: lightCamera.viewProjection,
        worldLight: WORLD_LIGHT,
        restPressure: frame.restPressure,
      };
    this.device.queue.writeBuffer(this.uniforms, 0, RENDER_PARAMS.pack(values));
    if (renderFeatures(s).shadow)
      this.device.queue.writeBuffer(this.lightUniforms, 0, RENDER_PARAMS.pack({ ...values, view: lightCamera.view, projection: lightCamera.projection, viewProjection: lightCamera.viewProjection }));
  }
}

/** An orthographic camera looking along the light at the tank, covering all of it (the shadow's map). */
function lightView(domain: Box): { view: mat4; projection: mat4; viewProjection: mat4 } {
  const centre = vec3.fromValues((domain.min[0] + domain.max[0]) / 2, (domain.min[1] + domain.max[1]) / 2, (domain.min[2] + domain.max[2]) / 2);
  const radius = 0.5 * Math.hypot(domain.max[0] - domain.min[0], domain.max[1] - domain.min[1], domain.max[2] - domain.min[2]);
  const eye = vec3.scaleAndAdd(vec3.create(), centre, WORLD_LIGHT, 2 * radius);
  const view = mat4.lookAt(mat4.create(), eye, centre, [0, 0, 1]);
  const projection = mat4.orthoZO(mat4.create(), -radius, radius, -radius, radius, radius, 3 * radius);
  return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
}
