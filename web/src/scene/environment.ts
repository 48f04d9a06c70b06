// What the glass reflects, the room itself: splitter-glass/three's
// RoomReflections (a PMREM capture of the scene from in front of the pane).
export { RoomReflections } from 'splitter-glass/three';
