import type { FluidApp } from './fluid-app.ts';
import { clampIntoTank, grabDepth, holdDelayMs, pointerRay, pushInteraction, rayAtViewDepth, type PushSample } from './push-geometry.ts';

export interface PointerOptions {
  /** Shown briefly when the wheel scrolls the page instead of zooming (e.g. "Ctrl + scroll to zoom"). */
  readonly hint?: (text: string) => void;
  /** Whether the embedding element has the keyboard focus (then the wheel zooms as after a click). */
  readonly focused?: () => boolean;
  /** Whether this click picks a particle to inspect (asked, and disarmed, on each press; Alt always picks). */
  readonly takePick?: () => boolean;
  /** After a pick: the id inspected, or null when the click was on no particle. */
  readonly picked?: (id: number | null) => void;
}

/** Cursor motion older than this does not count towards the push velocity [ms]. */
const VELOCITY_WINDOW_MS = 100;

/**
 * Pointer input on the canvas: Alt+click (or a click after the panel's "inspect a particle")
 * picks a particle to inspect; drag pushes the fluid (src/app/push-geometry.ts: around the fluid's
 * surface under the cursor, inside the tank, at the cursor's on-screen speed); right button,
 * Shift+drag or two fingers orbit; a pinch zooms, and so does the wheel with Ctrl/⌘ or once the
 * canvas was clicked or its element focused, as map embeds do: otherwise the wheel scrolls the page
 * past it. Returns a function that detaches the listeners.
 */
export function attachPointer(canvas: HTMLCanvasElement, app: FluidApp, options: PointerOptions = {}): () => void {
  const pointers = new Map<number, { x: number; y: number }>();
  let mode: 'push' | 'orbit' | 'pick' | null = null;
  let pinch = 0;
  /** The grab plane's view depth, and the cursor's recent positions on it. */
  let grab: { depth: number; samples: PushSample[] } | null = null;
  let holdTimer: ReturnType<typeof setTimeout> | undefined;
  let wheelActive = false;

  const rayAt = (clientX: number, clientY: number) => {
    const rect = canvas.getBoundingClientRect();
    const camera = app.camera.matrices(canvas.width / canvas.height);
    const u = (clientX - rect.left) / rect.width, v = (clientY - rect.top) / rect.height;
    return { camera, ray: pointerRay(camera, u * 2 - 1, 1 - v * 2), u, v };
  };

  const pushAt = (clientX: number, clientY: number) => {
    if (!grab) return;
    const { camera, ray } = rayAt(clientX, clientY);
    const params = app.scene.params;
    const point = clampIntoTank(rayAtViewDepth(camera, ray, grab.depth), params);
    const now = performance.now();
    const samples = grab.samples.filter((s) => now - s.wallMs <= VELOCITY_WINDOW_MS);
    const current = { point, wallMs: now };
    app.setInteraction(pushInteraction(current, samples[0] ?? grab.samples.at(-1) ?? null, app.pace, params));
    grab.samples = [...samples, current];
    clearTimeout(holdTimer);
    holdTimer = setTimeout(() => {
      if (grab && mode === 'push') app.setInteraction(pushInteraction(current, null, app.pace, params));
    }, holdDelayMs(app.pace));
  };

  const startPush = (event: PointerEvent) => {
    const { camera, ray, u, v } = rayAt(event.clientX, event.clientY);
    const params = app.scene.params;
    grab = { depth: grabDepth(camera, ray, params, null), samples: [] };
    pushAt(event.clientX, event.clientY);
    // The fluid's surface under the cursor, from the last frame's depth: the grab moves there once
    // it is known (a frame or two later).
    const [w, h] = app.renderer.gbufferSize;
    const started = grab;
    app.renderer
      .readDepthAt(u * w, v * h)
      .then((surface) => {
        if (grab !== started || surface === null) return;
        started.depth = grabDepth(camera, ray, params, surface);
      })
      .catch(() => undefined); // a lost device or a resized G-buffer: the mid-tank grab stays
  };

  const down = (event: PointerEvent) => {
    canvas.setPointerCapture(event.pointerId);
    wheelActive = true;
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    const orbit = event.button === 2 || event.shiftKey || pointers.size > 1 || !app.pushEnabled;
    const pick = pointers.size === 1 && event.button === 0 && ((options.takePick?.() ?? false) || event.altKey);
    mode = pick ? 'pick' : orbit ? 'orbit' : 'push';
    if (pointers.size > 1) {
      grab = null;
      app.setInteraction(null);
    }
    if (mode === 'push') startPush(event);
  };
  const move = (event: PointerEvent) => {
    const previous = pointers.get(event.pointerId);
    if (!previous) return;
    const dx = event.clientX - previous.x, dy = event.clientY - previous.y;
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (pointers.size === 2) {
      const [p, q] = [...pointers.values()];
      const distance = Math.hypot(p.x - q.x, p.y - q.y);
      if (pinch > 0) app.camera.zoom(pinch / distance);
      pinch = distance;
    }
    if (mode === 'orbit') app.camera.orbit(-dx * 0.006, dy * 0.006);
    else if (mode === 'push') pushAt(event.clientX, event.clientY);
  };
  const up = (event: PointerEvent) => {
    if (mode === 'pick' && pointers.has(event.pointerId)) {
      const { ray } = rayAt(event.clientX, event.clientY);
      app
        .pickAt(ray)
        .then((id) => options.picked?.(id))
        .catch((e: unknown) => console.warn('fluid: picking a particle failed', e));
    }
    pointers.delete(event.pointerId);
    if (pointers.size < 2) pinch = 0;
    if (pointers.size === 0) {
      mode = null;
      grab = null;
      clearTimeout(holdTimer);
      app.setInteraction(null);
    }
  };
  const leave = () => {
    if (pointers.size === 0) wheelActive = false;
  };
  const wheel = (event: WheelEvent) => {
    if (!(event.ctrlKey || event.metaKey || wheelActive || options.focused?.())) {
      options.hint?.(`${navigator.platform.startsWith('Mac') ? '⌘' : 'Ctrl'} + scroll to zoom, or click the simulation first`);
      return; // the page scrolls
    }
    event.preventDefault();
    app.camera.zoom(Math.exp(event.deltaY * 0.001));
  };
  const menu = (event: Event) => event.preventDefault();

  canvas.style.touchAction = 'none';
  const listeners: [string, EventListener, AddEventListenerOptions?][] = [
    ['pointerdown', down as EventListener],
    ['pointermove', move as EventListener],
    ['pointerup', up as EventListener],
    ['pointercancel', up as EventListener],
    ['pointerleave', leave],
    ['wheel', wheel as EventListener, { passive: false }],
    ['contextmenu', menu],
  ];
  for (const [type, listener, opts] of listeners) canvas.addEventListener(type, listener, opts);
  return () => {
    clearTimeout(holdTimer);
    for (const [type, listener] of listeners) canvas.removeEventListener(type, listener);
  };
}
