/** course-example.html and course-pipeline.html: register <sph-fluid> for the pages' embedded simulations. */
import { defineSphFluid } from './element.ts';

defineSphFluid();
