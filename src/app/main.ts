/** The demo page: one full-window simulation set up from the URL, with keyboard shortcuts. */
import { SCENES } from '../scenes/catalog.ts';
import { pageElement } from './page-element.ts';

// The demo page shows the panel; embeds and elements only when asked.
const element = pageElement({ controls: true });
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
