/** course-example.html: registers <sph-fluid> for the page's two embedded simulations. */
import { defineSphFluid } from './element.ts';

defineSphFluid();
