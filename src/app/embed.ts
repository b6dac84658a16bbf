/**
 * embed.html, for iframes: one simulation filling the frame, set up by URL parameters, without the
 * control panel unless `controls=1` is given.
 */
import { pageElement } from './page-element.ts';

document.body.append(pageElement({ controls: false }));
