// The crushed spots of the impacts are splitter-glass/three's (impactMarks.ts).
export { ImpactMarks, crushRadius } from 'splitter-glass/three';
