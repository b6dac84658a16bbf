/**
 * embed.html, for iframes: one simulation filling the frame, set up by URL parameters, without the
 * control panel unless `controls=1` is given.
 */
import { parseParams } from '../params/validate.ts';
import { defineSphFluid, SphFluidElement } from './element.ts';

defineSphFluid();
const element = new SphFluidElement();
const parsed = parseParams(new URLSearchParams(location.search));
element.pageDefaults = { controls: false };
element.urlValues = parsed.values;
element.urlErrors = parsed.errors;
element.urlNotes = parsed.notes;
element.id = 'fluid';
document.body.append(element);
