/** The demo page: one full-window simulation set up from the URL, with keyboard shortcuts. */
import { parseParams } from '../params/validate.ts';
import { SCENES } from '../scenes/catalog.ts';
import { defineSphFluid, SphFluidElement } from './element.ts';
import { pagePoster } from './poster.ts';

defineSphFluid();
// Created here, not in the HTML, so that the URL's values are set before it starts.
const element = new SphFluidElement();
// The poster shown where WebGPU is missing: the URL's `poster`, else the scene's from npm run posters.
const { params, poster } = pagePoster(new URLSearchParams(location.search), location.href);
const parsed = parseParams(params);
element.pageDefaults = { controls: true }; // the demo page shows the panel; embeds and elements only when asked
element.urlValues = parsed.values;
element.urlErrors = parsed.errors;
element.urlNotes = parsed.notes;
element.pagePoster = poster;
element.id = 'fluid';
document.getElementById('stage')!.append(element);

const title = document.getElementById('scene-title');
const describe = () => {
  const scene = element.params ? SCENES[element.params.scene] : undefined;
  if (title && scene) title.textContent = `${scene.title}: ${scene.description}`;
};
element.addEventListener('sph-ready', describe);
element.addEventListener('sph-change', describe);

// The shortcuts work wherever the focus is on this page (not only on the element).
window.addEventListener('keydown', (event) => {
  const target = event.target as HTMLElement | null;
  if (target && target !== document.body && target !== element) return;
  if (target === element) return; // the element handles its own keys
  if (event.key === ' ' || event.key === 'ArrowRight' || event.key === 'r' || event.key === 'R') {
    element.focus();
    element.dispatchEvent(new KeyboardEvent('keydown', { key: event.key }));
    event.preventDefault();
  }
});
