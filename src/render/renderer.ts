import { vec3, vec4 } from 'gl-matrix';
import { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../gpu/profiler.ts';
import type { Box } from '../physics/vec.ts';
import type { CameraMatrices } from './camera.ts';
import { GBuffer } from './gbuffer.ts';
import { CurvatureFlowPass } from './passes/curvature-flow.ts';
import { FluidRectPass } from './passes/fluid-rect.ts';
import { ShadePass, type ViewMode } from './passes/shade.ts';
import { SpheresPass, type ColorMode } from './passes/spheres.ts';
import type { ParticleSource } from './types.ts';
import { RENDER_PARAMS } from './uniforms.ts';

export interface RenderSettings {
  view: ViewMode;
  colorMode: ColorMode;
  /** Curvature-flow iterations, 0-100. */
  smoothingIterations: number;
  /** Impostor radius [m]. */
  particleRadius: number;
  /** Render resolution / output resolution, (0, 1]. */
  resolutionScale: number;
  /** Restrict the screen passes to the fluid's screen rectangle. */
  cullToFluid: boolean;
  /** Thickness absorption [1/m]; 0 skips the thickness pass. */
  absorption: number;
  /** Speed [m/s] or density deviation (fraction) at the top of the colour map. */
  colorRange: number;
  /** Draw the tank's edges. */
  showTank: boolean;
  /**
   * Leave out the passes the settings do not need (default true): no thickness pass without
   * absorption, no curvature flow at 0 iterations or in views that do not show it. False encodes
   * them at zero strength (absorption 0, flow step 0) — to measure the saving, and to test that it
   * changes nothing else.
   */
  prune: boolean;
}

export const DEFAULT_RENDER_SETTINGS: RenderSettings = {
  view: 'final',
  colorMode: 'uniform',
  smoothingIterations: 30,
  particleRadius: 0.002,
  resolutionScale: 1,
  cullToFluid: true,
  absorption: 120,
  colorRange: 1,
  showTank: true,
  prune: true,
};

/** Curvature-flow iterations an unpruned frame runs when the settings ask for none (at step 0). */
const UNPRUNED_ITERATIONS = 30;

/** What a frame shows: the particles, the camera, the tank. */
export interface FrameInputs {
  readonly particles: ParticleSource;
  readonly camera: CameraMatrices;
  readonly domain: Box;
  readonly restDensity: number;
}

/** Passes each view needs (the others are not encoded), and the flow's iterations. */
function needs(s: RenderSettings): { thickness: boolean; flow: boolean; iterations: number } {
  if (!s.prune) return { thickness: true, flow: true, iterations: Math.max(s.smoothingIterations, UNPRUNED_ITERATIONS) };
  const flow = s.smoothingIterations > 0 && (s.view === 'final' || s.view === 'smoothed-depth' || s.view === 'normals');
  return {
    thickness: (s.view === 'final' && s.absorption > 0) || s.view === 'thickness',
    flow,
    iterations: flow ? s.smoothingIterations : 0,
  };
}

/**
 * Screen-space fluid rendering (van der Laan et al. 2009) of the simulation's particle buffers,
 * which it only reads: fluid-rect → spheres (G-buffer) → thickness → curvature-flow → shade.
 */
export class Renderer {
  readonly buffers: BufferRegistry;
  private readonly uniforms: GPUBuffer;
  private readonly uniformGroup: GPUBindGroup;
  private gbuffer?: GBuffer;
  private outputWidth = 0;
  private outputHeight = 0;
  private settings: RenderSettings;
  private smoothed?: GPUTexture;

  private constructor(
    private readonly device: GPUDevice,
    private readonly spheres: SpheresPass,
    private readonly rect: FluidRectPass,
    private readonly flow: CurvatureFlowPass,
    private readonly shade: ShadePass,
    uniforms: GPUBuffer,
    uniformLayout: GPUBindGroupLayout,
    registry: BufferRegistry,
    settings: RenderSettings,
  ) {
    this.buffers = registry;
    this.uniforms = uniforms;
    this.uniformGroup = device.createBindGroup({ label: 'render params', layout: uniformLayout, entries: [{ binding: 0, resource: { buffer: uniforms } }] });
    this.settings = settings;
  }

  static async create(device: GPUDevice, format: GPUTextureFormat, settings: Partial<RenderSettings> = {}): Promise<Renderer> {
    const registry = new BufferRegistry(device);
    const uniforms = registry.create({ label: 'render params', size: RENDER_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const uniformLayout = device.createBindGroupLayout({
      label: 'render params',
      entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } }],
    });
    const [spheres, rect, flow, shade] = await Promise.all([
      SpheresPass.create(device, uniformLayout),
      FluidRectPass.create(device, registry, uniforms),
      CurvatureFlowPass.create(device),
      ShadePass.create(device, format),
    ]);
    const renderer = new Renderer(device, spheres, rect, flow, shade, uniforms, uniformLayout, registry, { ...DEFAULT_RENDER_SETTINGS, ...settings });
    await renderer.setSettings(renderer.settings);
    return renderer;
  }

  get current(): Readonly<RenderSettings> {
    return this.settings;
  }

  /** Labels of the passes a frame encodes with the current settings, in order. */
  get passLabels(): string[] {
    const n = needs(this.settings);
    return ['fluid-rect', 'spheres', ...(n.thickness ? ['thickness'] : []), ...(n.flow ? ['curvature-flow'] : []), 'shade'];
  }

  /** New settings; builds the pipelines a new view or colour mode needs (once each). */
  async setSettings(settings: Partial<RenderSettings>): Promise<void> {
    const next = { ...this.settings, ...settings };
    if (!(next.smoothingIterations >= 0 && next.smoothingIterations <= 100 && Number.isInteger(next.smoothingIterations)))
      throw new RangeError(`smoothing iterations must be a whole number in 0-100, got ${next.smoothingIterations}`);
    if (!(next.resolutionScale > 0 && next.resolutionScale <= 1)) throw new RangeError(`resolution scale must be in (0, 1], got ${next.resolutionScale}`);
    await Promise.all([this.spheres.prepare(next.colorMode), this.shade.prepare(next.view)]);
    const rescale = next.resolutionScale !== this.settings.resolutionScale;
    this.settings = next;
    if (rescale && this.outputWidth > 0) this.resize(this.outputWidth, this.outputHeight);
  }

  /** Output size in pixels; the G-buffer follows at the resolution scale. */
  resize(width: number, height: number): void {
    const w = Math.max(1, Math.round(width * this.settings.resolutionScale));
    const h = Math.max(1, Math.round(height * this.settings.resolutionScale));
    this.outputWidth = width;
    this.outputHeight = height;
    if (this.gbuffer && this.gbuffer.width === w && this.gbuffer.height === h) return;
    this.gbuffer?.destroy();
    this.gbuffer = new GBuffer(this.device, w, h);
    this.flow.bind(this.gbuffer, this.uniforms, this.rect.rect);
  }

  get gbufferSize(): [number, number] {
    return this.gbuffer ? [this.gbuffer.width, this.gbuffer.height] : [0, 0];
  }

  /** Encodes one frame into `output` (a view of a texture of the size given to resize()). */
  encode(encoder: GPUCommandEncoder, output: GPUTextureView, frame: FrameInputs, profiler?: GpuProfiler): void {
    const g = this.gbuffer;
    if (!g) throw new Error('Renderer.resize() must be called before the first frame');
    const s = this.settings;
    this.writeUniforms(frame, g);
    const n = needs(s);
    this.rect.encode(encoder, frame.particles.positions, frame.particles.count, profiler);
    this.spheres.encodeGBuffer(encoder, g, frame.particles, s.colorMode, this.uniformGroup, profiler);
    if (n.thickness) this.spheres.encodeThickness(encoder, g, frame.particles, this.uniformGroup, profiler);
    const iterations = n.iterations;
    this.flow.encode(encoder, iterations, this.rect.tiles, profiler);
    this.smoothed = CurvatureFlowPass.result(g, iterations);
    this.shade.encode(
      encoder,
      output,
      s.view,
      this.uniforms,
      { rawDepth: g.rawDepth, smoothDepth: this.smoothed, color: g.color, thickness: g.thickness, rect: this.rect.rect },
      { tank: s.showTank },
      profiler,
    );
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

  destroy(): void {
    this.gbuffer?.destroy();
    this.gbuffer = undefined;
    this.buffers.destroyAll();
  }

  private writeUniforms(frame: FrameInputs, g: GBuffer): void {
    const s = this.settings;
    const c = frame.camera;
    // A light from above, to the side and in front, fixed in the world, as a view-space direction (w = 0).
    const world = vec4.transformMat4(vec4.create(), [0.35, 1.0, 0.45, 0], c.view);
    const light = vec3.normalize(vec3.create(), [world[0], world[1], world[2]]);
    this.device.queue.writeBuffer(
      this.uniforms,
      0,
      RENDER_PARAMS.pack({
        view: c.view,
        projection: c.projection,
        inverseProjection: c.inverseProjection,
        viewProjection: c.viewProjection,
        lightDirection: light,
        particleRadius: s.particleRadius,
        thicknessScale: 3,
        absorption: s.absorption,
        _pad2: [0, 0],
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
        _pad3: [0, 0],
        domainMin: frame.domain.min,
        _pad0: 0,
        domainMax: frame.domain.max,
        _pad1: 0,
      }),
    );
  }
}
