// The flights marked on videos as a flights file (data/flights/README.md) that the core's
// reader and Calibrate take: designs embedded, so the file stands alone, optionally merged
// with the shipped example set (whose designs stay paths relative to it).
import { snapshotJson } from './marks.mjs';

/// The *.flights.json object of the measured flights ({name, design, snapshots}).
export function measuredFlightsFile(measured) {
  return {
    format: 'bamboo-copter-flights',
    version: 1,
    name: 'measured in the app',
    synthetic: false,
    source: 'marked on videos in the Measure panel',
    flights: measured.map((m) => ({
      name: m.name,
      role: 'training',
      design: m.design,
      snapshots: m.snapshots.map(snapshotJson),
    })),
  };
}

/// The example set's file object with the measured flights added to its flights.
export function mergedWithExample(exampleFile, measured) {
  return {
    ...exampleFile,
    name: `${exampleFile.name} + measured`,
    synthetic: false,
    flights: [...exampleFile.flights, ...measuredFlightsFile(measured).flights],
  };
}
