// The widgets that exist. A widget's id is the id of the topic (and lesson section) it serves.
// The build refuses a lesson that embeds an id missing from this list.
export const WIDGET_IDS = ['polaire-2d', 'euler-conventions', 'slerp'];
