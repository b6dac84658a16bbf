import type { ParamValues } from '../params/schema.ts';
import { neighbourCapacity } from '../sim/uniforms.ts';
import { ColorLegend } from './color-legend.ts';
import type { FluidApp } from './fluid-app.ts';
import { InspectorPanel } from './inspector-panel.ts';
import { steppedPassLabels } from './pass-stepper.ts';
import { PASS_GUIDE } from './pipeline-guide.ts';
import { PipelinePanel } from './pipeline-panel.ts';
import { StatsOverlay } from './stats-overlay.ts';
import { readGrid } from '../sim/probe.ts';

/**
 * What the <sph-fluid> element shows of the running app besides the fluid: the stats overlay, the
 * colour legend, the pipeline mode's panel and the inspector, each kept in step with the app's
 * events. These follow the app alone (no user action reaches them but the inspector's ×), so they
 * are wired here, apart from the element's lifecycle and controls.
 */
export class ElementReadouts {
  readonly stats: StatsOverlay;
  readonly legend: ColorLegend;
  readonly pipeline: PipelinePanel;
  readonly inspector: InspectorPanel;

  /** `restDensity`: the current scene's ρ0 [kg/m³]; `stopInspecting`: the inspector's ×. */
  constructor(doc: Document, restDensity: () => number, stopInspecting: () => void) {
    this.stats = new StatsOverlay(doc);
    this.legend = new ColorLegend(doc);
    this.pipeline = new PipelinePanel(doc);
    this.inspector = new InspectorPanel(doc, restDensity, stopInspecting);
    this.stats.element.hidden = true; // until the simulation runs
  }

  /** Shows `app` now and follows its events; returns the unsubscribe functions. */
  attach(app: FluidApp): (() => void)[] {
    this.showStats(app.params);
    this.inspector.update(app.simulation.inspected, null);
    this.showPipeline(app);
    this.updateLegend(app);
    return [
      app.events.on('stats', (s) => {
        this.stats.update(s);
        this.pipeline.noteTimes(s.passes);
      }),
      app.events.on('reset', () => this.stats.reset()),
      app.events.on('inspection', (i) => this.inspector.update(app.simulation.inspected, i)),
      app.events.on('pass', (p) => {
        this.pipeline.passRan(p.label, p.index, p.labels);
        if (PASS_GUIDE[p.label]?.offsets)
          readGrid(app.simulation)
            .then((grid) => this.pipeline.showOffsets(grid))
            .catch(() => undefined); // a rebuilt simulation: the next pass shows them again
      }),
      app.events.on('render', () => this.updateLegend(app)),
      app.events.on('change', (c) => {
        if (c.keys.includes('inspect') || c.keys.includes('scene') || c.keys.includes('particles')) this.inspector.update(app.simulation.inspected, null);
        this.showPipeline(app);
        this.showStats(c.values);
        this.updateLegend(app);
      }),
    ];
  }

  private showStats(values: Readonly<ParamValues>): void {
    this.stats.element.hidden = !values.stats;
  }

  /** The pipeline panel, in the pipeline mode. */
  private showPipeline(app: FluidApp): void {
    const labels = steppedPassLabels(app.simulation);
    if (!app.params.pipeline) this.pipeline.reset();
    this.pipeline.show(app.params.pipeline, labels, app.simulation.passesDone);
  }

  /** The legend of the colour mode, with what the pipeline modes label: the voxel edge, the count, the lists' capacity. */
  private updateLegend(app: FluidApp): void {
    const sim = app.simulation;
    this.legend.update(app.renderer.current, { voxelSize: sim.gridSpec.cellSize, particleCount: sim.particleCount, listCapacity: neighbourCapacity(sim.state.neighbourStride) });
  }
}
