import { colorMap } from '../render/color-map.ts';
import { formatNumber } from '../params/format.ts';
import { SLICE_RANGE } from '../render/passes/density-slice.ts';
import { GRID_FULL_COUNT } from '../render/passes/grid.ts';
import type { RenderSettings } from '../render/settings.ts';

const STOPS = 11;

/** Hard-edged blocks of unrelated colours: what neighbouring voxels look like in the voxel mode. */
const VOXEL_STRIP = `linear-gradient(to right, ${['#d98c3f', '#4fb0c6', '#a3d65c', '#c75fa8', '#e6d65a', '#5a74d9', '#66c28f', '#d9605a']
  .map((c, k, all) => `${c} ${((100 * k) / all.length).toFixed(1)}% ${((100 * (k + 1)) / all.length).toFixed(1)}%`)
  .join(', ')})`;

interface Legend {
  readonly title: string;
  readonly texts: readonly string[];
}

const SLICE_LEGEND: Legend = { title: 'density slice ρ/ρ0 − 1', texts: [`≤ −${100 * SLICE_RANGE} %`, '0', `≥ +${100 * SLICE_RANGE} %`] };
const GRID_LEGEND: Legend = { title: 'particles in an occupied voxel', texts: ['1', '2–3', `≥ ${GRID_FULL_COUNT}`] };

/**
 * The scale of the colour modes: for speed, density, pressure, sorted index and neighbour count the colour
 * map as a bar with its ends and middle labelled in the mode's units; for voxels a strip of voxel
 * colours and the voxel's edge. Hidden in uniform colour and in views without colour.
 */
export class ColorLegend {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly labels: HTMLElement[];
  private readonly bar: HTMLElement;
  private readonly mapBackground: string;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-legend';
    this.title = doc.createElement('div');
    const bar = doc.createElement('div');
    bar.className = 'sph-legend-bar';
    const stops = Array.from({ length: STOPS }, (_, k) => {
      const [r, g, b] = colorMap(k / (STOPS - 1)).map((c) => Math.round(255 * c));
      return `rgb(${r}, ${g}, ${b}) ${((100 * k) / (STOPS - 1)).toFixed(0)}%`;
    });
    this.mapBackground = `linear-gradient(to right, ${stops.join(', ')})`;
    bar.style.background = this.mapBackground;
    this.bar = bar;
    const scale = doc.createElement('div');
    scale.className = 'sph-legend-scale';
    this.labels = [0, 1, 2].map(() => doc.createElement('span'));
    scale.append(...this.labels);
    this.element.append(this.title, bar, scale);
    this.element.hidden = true;
  }

  /**
   * Shows the scale of the current mode (speed: 0 … range m/s; density: ρ/ρ0 − 1 in ± range; pressure: 0 … range Pa;
   * sorted: index 0 … N − 1; voxel: the grid's voxel edge; neighbours: 0 … the list's capacity); with
   * the uniform colour, that of the density slice or the occupied voxels where one is drawn.
   */
  update(settings: Pick<RenderSettings, 'colorMode' | 'colorRange' | 'view' | 'grid' | 'slice'>, grid: { voxelSize: number; particleCount: number; listCapacity: number }): void {
    const mode = settings.colorMode;
    const coloured = mode !== 'uniform' && (settings.view === 'final' || settings.view === 'spheres');
    const shown = coloured ? this.mode(mode, settings.colorRange, grid) : settings.slice ? SLICE_LEGEND : settings.grid ? GRID_LEGEND : null;
    this.element.hidden = shown === null;
    if (!shown) return;
    this.bar.style.background = mode === 'voxel' && coloured ? VOXEL_STRIP : this.mapBackground;
    this.title.textContent = shown.title;
    this.labels.forEach((label, k) => (label.textContent = shown.texts[k]));
  }

  private mode(mode: Exclude<RenderSettings['colorMode'], 'uniform'>, r: number, grid: { voxelSize: number; particleCount: number; listCapacity: number }): Legend {
    const n = grid.particleCount;
    const legend: Record<typeof mode, Legend> = {
      speed: { title: 'speed |v|', texts: ['0', `${(r / 2).toPrecision(2)}`, `≥ ${r.toPrecision(2)} m/s`] },
      acceleration: { title: 'acceleration |a|', texts: ['0', `${formatNumber(r / 2)}`, `≥ ${formatNumber(r)} m/s²`] },
      density: { title: 'density ρ/ρ0 − 1', texts: [`≤ −${(100 * r).toPrecision(2)} %`, '0', `≥ +${(100 * r).toPrecision(2)} %`] },
      pressure: { title: 'pressure p', texts: ['≤ 0', `${formatNumber(r / 2)}`, `≥ ${formatNumber(r)} Pa`] },
      sorted: { title: 'index after the sort', texts: ['0', `${Math.floor((n - 1) / 2).toLocaleString('en')}`, `${(n - 1).toLocaleString('en')}`] },
      voxel: { title: 'voxel of the grid (one colour each)', texts: ['', `edge ${(1000 * grid.voxelSize).toPrecision(3)} mm`, ''] },
      neighbours: { title: 'neighbours within h', texts: ['0', `${Math.round(grid.listCapacity / 2)}`, `≥ ${grid.listCapacity} (list full)`] },
    };
    return legend[mode];
  }
}
