// lil-gui's stylesheet (not in its package exports: vite.config.ts aliases the file).
import guiCss from 'lil-gui-style?inline';

/** Styles of the <sph-fluid> element's shadow root (lil-gui's own styles included, since they cannot reach into it). */
export const ELEMENT_CSS = `
${guiCss}
:host { display: block; position: relative; width: 640px; height: 400px; overflow: hidden; background: #1b1f25; contain: content; }
:host(:focus) { outline: 2px solid #4aa3f0; outline-offset: -2px; }
.sph-root { position: absolute; inset: 0; font: 12px/1.35 system-ui, sans-serif; color: #e8edf3; }
canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.sph-stats { position: absolute; left: 8px; top: 8px; padding: 6px 8px; background: rgba(10, 14, 20, 0.62); border-radius: 4px;
  font: 11px/1.4 ui-monospace, SFMono-Regular, Menlo, monospace; cursor: pointer; user-select: none; max-width: calc(100% - 16px); }
.sph-stats[hidden] { display: none; }
.sph-breakdown { margin-top: 4px; padding-top: 4px; border-top: 1px solid rgba(255, 255, 255, 0.2); }
.sph-legend { position: absolute; left: 8px; bottom: 8px; width: 160px; padding: 4px 6px; background: rgba(10, 14, 20, 0.62); border-radius: 4px; font-size: 11px; pointer-events: none; }
.sph-legend[hidden] { display: none; }
.sph-legend-bar { height: 8px; margin: 3px 0 2px; border-radius: 2px; }
.sph-legend-scale { display: flex; justify-content: space-between; }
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
.sph-unavailable { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; padding: 24px; text-align: center; font-size: 14px; }
`;
