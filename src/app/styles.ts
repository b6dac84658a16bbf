// lil-gui's stylesheet (not in its package exports: vite.config.ts aliases the file).
import guiCss from 'lil-gui-style?inline';

/**
 * Below this width [CSS px] an element counts as narrow (a phone held upright): the panel, 280 px
 * wide, would cover more than half of it, so it starts collapsed, and the overlay moves under the
 * panel's title bar.
 */
export const NARROW_WIDTH = 560;

/** Styles of the <sph-fluid> element's shadow root (lil-gui's own styles included, since they cannot reach into it). */
export const ELEMENT_CSS = `
${guiCss}
:host { display: block; position: relative; width: 640px; height: 400px; overflow: hidden; background: #1b1f25; contain: content; }
:host(:focus) { outline: 2px solid #4aa3f0; outline-offset: -2px; }
.sph-root { position: absolute; inset: 0; font: 12px/1.35 system-ui, sans-serif; color: #e8edf3; container-type: inline-size; }
canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.sph-stats { position: absolute; left: 8px; top: 8px; padding: 4px 8px; background: rgba(10, 14, 20, 0.62); border-radius: 4px;
  font: 11px/1.4 ui-monospace, SFMono-Regular, Menlo, monospace; cursor: pointer; user-select: none; max-width: calc(100% - 16px); }
/* Padding inside the width, so that the overlay ends 8 px inside the right edge; never taller than the element. */
.sph-stats { box-sizing: border-box; max-height: calc(100% - 16px); overflow-y: auto; overflow-wrap: anywhere; }
/* Under the collapsed panel's title bar (at most 36 px tall, with lil-gui's touch styles). */
@container (max-width: ${NARROW_WIDTH - 0.02}px) { .sph-stats { top: 44px; max-height: calc(100% - 52px); } }
.sph-stats[hidden] { display: none; }
.sph-stats-head { display: flex; gap: 6px; align-items: baseline; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }
.sph-stats-toggle { font: inherit; border: none; background: transparent; color: inherit; padding: 0 2px; cursor: pointer; }
.sph-stats-lines { margin-top: 2px; }
.sph-stats-lines[hidden], .sph-breakdown[hidden] { display: none; }
.sph-breakdown { margin-top: 4px; padding-top: 4px; border-top: 1px solid rgba(255, 255, 255, 0.2); }
.sph-legend { position: absolute; left: 8px; bottom: 8px; width: 160px; padding: 4px 6px; background: rgba(10, 14, 20, 0.62); border-radius: 4px; font-size: 11px; pointer-events: none; }
.sph-legend[hidden] { display: none; }
.sph-legend-bar { height: 8px; margin: 3px 0 2px; border-radius: 2px; }
.sph-legend-scale { display: flex; justify-content: space-between; }
.sph-inspector { position: absolute; right: 8px; bottom: 8px; width: 390px; box-sizing: border-box; max-width: calc(100% - 16px); max-height: calc(100% - 16px); overflow-y: auto;
  padding: 4px 8px 6px; background: rgba(10, 14, 20, 0.78); border-radius: 4px; font: 11px/1.4 ui-monospace, SFMono-Regular, Menlo, monospace; }
.sph-inspector[hidden] { display: none; }
.sph-inspector-head { display: flex; justify-content: space-between; align-items: center; font-weight: 600; }
.sph-inspector .sph-close { font: inherit; font-size: 15px; border: none; background: transparent; color: inherit; cursor: pointer; padding: 0 2px; }
.sph-inspector table { border-collapse: collapse; margin-top: 3px; width: 100%; }
.sph-inspector th { text-align: left; font-weight: normal; opacity: 0.7; }
.sph-inspector td, .sph-inspector th { padding: 0 4px 0 0; white-space: nowrap; }
.sph-pipeline { position: absolute; left: 8px; bottom: 84px; width: 330px; box-sizing: border-box; max-width: calc(100% - 16px); max-height: calc(100% - 140px); overflow-y: auto;
  padding: 5px 8px 6px; background: rgba(10, 14, 20, 0.78); border-radius: 4px; font-size: 12px; line-height: 1.4; }
.sph-pipeline[hidden] { display: none; }
.sph-pipeline-list { display: flex; flex-wrap: wrap; gap: 2px 4px; margin-bottom: 4px; font: 10px/1.4 ui-monospace, SFMono-Regular, Menlo, monospace; }
.sph-pipeline-list span { padding: 0 4px; border-radius: 3px; background: rgba(255, 255, 255, 0.08); opacity: 0.7; }
.sph-pipeline-list .sph-pipeline-done { opacity: 0.45; }
.sph-pipeline-list .sph-pipeline-current { background: #2f7fd8; opacity: 1; }
.sph-pipeline-stage { font-weight: 600; }
.sph-pipeline-extra { margin-top: 3px; opacity: 0.85; }
.sph-swatch { display: inline-block; width: 8px; height: 8px; margin-right: 4px; border-radius: 2px; }
.sph-panel { position: absolute; right: 0; top: 0; max-height: 100%; overflow: auto; }
.sph-panel[hidden] { display: none; }
.sph-messages { position: absolute; left: 8px; right: 8px; bottom: 8px; display: flex; flex-direction: column; gap: 4px; pointer-events: none; }
.sph-message { pointer-events: auto; display: flex; gap: 8px; align-items: center; padding: 6px 8px; border-radius: 4px;
  background: rgba(120, 20, 20, 0.92); color: #fff; box-shadow: 0 1px 4px rgba(0, 0, 0, 0.4); }
.sph-message.sph-warning { background: rgba(130, 90, 10, 0.92); }
.sph-message.sph-info { background: rgba(20, 60, 110, 0.92); }
.sph-message span { flex: 1; }
.sph-message button { font: inherit; border: 1px solid rgba(255, 255, 255, 0.5); background: transparent; color: inherit; border-radius: 3px; padding: 1px 8px; cursor: pointer; }
.sph-message .sph-close { border: none; font-size: 16px; padding: 0 4px; }
.sph-card-area { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; padding: 16px; pointer-events: none; }
.sph-card-area[hidden] { display: none; }
.sph-card-area.sph-card-compact { align-items: flex-end; }
.sph-card-compact .sph-card { max-width: min(560px, 100%); padding: 8px 14px; font-size: 12px; background: rgba(16, 21, 29, 0.82); }
.sph-card-compact .sph-card h2 { display: inline; margin: 0 6px 0 0; font-size: 13px; }
.sph-card-compact .sph-card-text { display: inline; }
.sph-poster { position: absolute; inset: 0; background: #1b1f25; }
.sph-poster[hidden] { display: none; }
.sph-poster img, .sph-poster video { width: 100%; height: 100%; object-fit: contain; display: block; }
.sph-card { pointer-events: auto; max-width: min(460px, 100%); max-height: 100%; overflow: auto; box-sizing: border-box; padding: 16px 20px; border-radius: 8px;
  background: rgba(16, 21, 29, 0.94); box-shadow: 0 2px 12px rgba(0, 0, 0, 0.5); text-align: center; font-size: 13px; line-height: 1.5; }
.sph-card h2 { margin: 0 0 6px; font-size: 15px; }
.sph-spinner { display: inline-block; width: 14px; height: 14px; margin-right: 8px; vertical-align: -2px; border: 2px solid rgba(255, 255, 255, 0.25);
  border-top-color: #8cc4ff; border-radius: 50%; animation: sph-spin 0.9s linear infinite; }
@keyframes sph-spin { to { transform: rotate(360deg); } }
@media (prefers-reduced-motion: reduce) { .sph-spinner { animation: none; } }
.sph-hint { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); padding: 8px 14px; border-radius: 6px; background: rgba(0, 0, 0, 0.72);
  font-size: 14px; pointer-events: none; opacity: 0; transition: opacity 0.2s; }
.sph-hint.sph-shown { opacity: 1; }
`;
