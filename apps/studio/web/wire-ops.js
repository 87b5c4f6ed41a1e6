// Generated from src/studio/wire_ops.h (wireOpsModule); do not edit. The opcodes of the
// studio wire's op lists (OP) and of the segments inside a path op (SEG).
export const OP = Object.freeze({ style: 1, polyline: 2, polygon: 3, circle: 4, bezier: 5, point: 6, path: 7, image: 8, pick: 9, material: 10, facet: 11, mesh: 12, segment: 13, light: 14 });
export const SEG = Object.freeze({ move: 0, line: 1, cubic: 2, close: 3 });
