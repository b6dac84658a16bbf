import type { FluidApp } from './fluid-app.ts';

/**
 * The live validation's time series as CSV (src/app/live-series.ts) with the name a download of it
 * gets; throws with what to do when there is none yet.
 */
export function seriesDownload(app: FluidApp): { blob: Blob; name: string } {
  const series = app.series;
  if (!app.scene.scene.reference && !app.scene.scene.bodies)
    throw new Error(`the ${app.params.scene} scene has no live validation (the dam break, the hydrostatic tank and the scenes with bodies have one)`);
  if (series.length === 0) throw new Error('no readings yet: the live validation reads the state every 500 ms while the statistics are shown (stats on)');
  return { blob: new Blob([series.csv()], { type: 'text/csv' }), name: `${app.params.scene}-series.csv` };
}
