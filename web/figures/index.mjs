// The lessons' computed figures, by id: `::figure[Légende]{#id}` in a lesson. Each draws with
// the core at build time, like the widgets' posters.
import * as slerpArcPlan from './slerp-arc-plan.mjs';

export const FIGURES = { [slerpArcPlan.id]: slerpArcPlan };
