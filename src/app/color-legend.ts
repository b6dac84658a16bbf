import { colorMap } from '../render/color-map.ts';
import type { RenderSettings } from '../render/renderer.ts';

const STOPS = 11;

/**
 * The scale of the speed and density colour modes: the colour map as a bar with its ends and
 * middle labelled in the mode's units. Hidden in uniform colour and in views without colour.
 */
export class ColorLegend {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly labels: HTMLElement[];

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
    bar.style.background = `linear-gradient(to right, ${stops.join(', ')})`;
    const scale = doc.createElement('div');
    scale.className = 'sph-legend-scale';
    this.labels = [0, 1, 2].map(() => doc.createElement('span'));
    scale.append(...this.labels);
    this.element.append(this.title, bar, scale);
    this.element.hidden = true;
  }

  /** Shows the scale of the current mode (speed: 0 … range m/s; density: ρ/ρ0 − 1 in ± range). */
  update(settings: Pick<RenderSettings, 'colorMode' | 'colorRange' | 'view'>): void {
    const shown = settings.colorMode !== 'uniform' && (settings.view === 'final' || settings.view === 'spheres');
    this.element.hidden = !shown;
    if (!shown) return;
    const r = settings.colorRange;
    const texts =
      settings.colorMode === 'speed'
        ? ['0', `${(r / 2).toPrecision(2)}`, `≥ ${r.toPrecision(2)} m/s`]
        : [`≤ −${(100 * r).toPrecision(2)} %`, '0', `≥ +${(100 * r).toPrecision(2)} %`];
    this.title.textContent = settings.colorMode === 'speed' ? 'speed |v|' : 'density ρ/ρ0 − 1';
    this.labels.forEach((label, k) => (label.textContent = texts[k]));
  }
}
