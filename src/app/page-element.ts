import type { ParamValues } from '../params/schema.ts';
import { parseParams } from '../params/validate.ts';
import { defineSphFluid, SphFluidElement } from './element.ts';
import { pagePoster } from './poster.ts';

/**
 * The element of a page set up by its URL (index.html, embed.html): the URL's values with their
 * errors and notes, under `pageDefaults`, and the poster shown where WebGPU is missing (the URL's
 * `poster`, else the scene's from npm run posters). Created in script, not in the HTML, so that
 * the values are set before it starts.
 */
export function pageElement(pageDefaults: Partial<ParamValues>): SphFluidElement {
  defineSphFluid();
  const element = new SphFluidElement();
  const { params, poster } = pagePoster(new URLSearchParams(location.search), location.href);
  const parsed = parseParams(params);
  element.pageDefaults = pageDefaults;
  element.urlValues = parsed.values;
  element.urlErrors = parsed.errors;
  element.urlNotes = parsed.notes;
  element.pagePoster = poster;
  element.id = 'fluid';
  return element;
}
