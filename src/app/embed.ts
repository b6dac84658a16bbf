/**
 * embed.html, for iframes: one simulation filling the frame, set up by URL parameters, without the
 * control panel unless `controls=1` is given.
 */
import { parseParams } from '../params/validate.ts';
import { defineSphFluid, SphFluidElement } from './element.ts';
import { pagePoster } from './poster.ts';

defineSphFluid();
const element = new SphFluidElement();
// The poster shown where WebGPU is missing: the URL's `poster`, else the scene's from npm run posters.
const { params, poster } = pagePoster(new URLSearchParams(location.search), location.href);
const parsed = parseParams(params);
element.pageDefaults = { controls: false };
element.urlValues = parsed.values;
element.urlErrors = parsed.errors;
element.urlNotes = parsed.notes;
element.pagePoster = poster;
element.id = 'fluid';
document.body.append(element);
