import { mat4, vec3, vec4 } from 'gl-matrix';
import type { FluidApp } from './fluid-app.ts';

/**
 * Pointer input on the canvas: drag pushes the fluid (a force around the point under the cursor,
 * on the plane through the tank's centre facing the camera); right button, Shift+drag or two
 * fingers orbit; the wheel or a pinch zooms. Returns a function that detaches the listeners.
 */
export function attachPointer(canvas: HTMLCanvasElement, app: FluidApp): () => void {
  const pointers = new Map<number, { x: number; y: number }>();
  let mode: 'push' | 'orbit' | null = null;
  let last: { point: vec3; time: number } | null = null;
  let pinch = 0;

  const worldPoint = (clientX: number, clientY: number): vec3 => {
    const rect = canvas.getBoundingClientRect();
    const ndc = [((clientX - rect.left) / rect.width) * 2 - 1, 1 - ((clientY - rect.top) / rect.height) * 2];
    const m = app.camera.matrices(canvas.width / canvas.height);
    const inverse = mat4.invert(mat4.create(), m.viewProjection)!;
    const near = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], 0, 1], inverse);
    const far = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], 1, 1], inverse);
    const a = vec3.fromValues(near[0] / near[3], near[1] / near[3], near[2] / near[3]);
    const b = vec3.fromValues(far[0] / far[3], far[1] / far[3], far[2] / far[3]);
    const direction = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), b, a));
    const { min, max } = app.scene.params.domain;
    const centre = vec3.fromValues((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2);
    const normal = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), m.eye, centre));
    const t = vec3.dot(vec3.subtract(vec3.create(), centre, a), normal) / vec3.dot(direction, normal);
    return vec3.scaleAndAdd(vec3.create(), a, direction, t);
  };

  const push = (event: PointerEvent) => {
    const point = worldPoint(event.clientX, event.clientY);
    const now = performance.now();
    const p = app.scene.params;
    // The fluid follows the cursor on screen: its velocity is the cursor's displacement per
    // simulated (not wall) time of a frame.
    const simSecondsPerWallSecond = (app.params.substeps * p.timeStep) / (1 / 60);
    const velocity: [number, number, number] = [0, 0, 0];
    if (last && now > last.time) {
      const simDt = ((now - last.time) / 1000) * simSecondsPerWallSecond;
      for (let a = 0; a < 3; a++) velocity[a] = (point[a] - last.point[a]) / simDt;
    }
    last = { point, time: now };
    const extent = Math.max(...[0, 1, 2].map((a) => p.domain.max[a] - p.domain.min[a]));
    app.setInteraction({
      point: [point[0], point[1], point[2]],
      velocity,
      radius: 0.12 * extent,
      strength: 0.7 / (app.params.substeps * p.timeStep),
    });
  };

  const down = (event: PointerEvent) => {
    canvas.setPointerCapture(event.pointerId);
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    const orbit = event.button === 2 || event.shiftKey || pointers.size > 1 || !app.pushEnabled;
    mode = orbit ? 'orbit' : 'push';
    if (pointers.size > 1) app.setInteraction(null);
    last = null;
    if (mode === 'push') push(event);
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
    else if (mode === 'push') push(event);
  };
  const up = (event: PointerEvent) => {
    pointers.delete(event.pointerId);
    if (pointers.size < 2) pinch = 0;
    if (pointers.size === 0) {
      mode = null;
      app.setInteraction(null);
    }
  };
  const wheel = (event: WheelEvent) => {
    event.preventDefault();
    app.camera.zoom(Math.exp(event.deltaY * 0.001));
  };
  const menu = (event: Event) => event.preventDefault();

  canvas.style.touchAction = 'none';
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('contextmenu', menu);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('contextmenu', menu);
  };
}
