// Refusals cross the boundary as JS Errors carrying the core's message, and a refused input
// changes nothing. Mirrors tests/core/design_io_test.cpp
// (DesignIoTest.ShippedInvalidFilesAreRefusedNamingTheirField) and tests/core/aero_test.cpp
// (Aero.EachRejectionNamesItsField).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import { bamboo, DATA, exampleDesigns, invalidDesigns } from './support.mjs';

const classic = () => exampleDesigns().find((d) => d.name === 'classic-two-blade').text;
const defaultAero = () => readFileSync(`${DATA}aero/default.aero.json`, 'utf8');

test('every shipped malformed design is refused naming its field, by every entry point', async () => {
  const b = await bamboo();
  const cases = invalidDesigns();
  assert.ok(cases.length >= 5, 'the README table lists the invalid files');
  for (const { file, field, text } of cases) {
    const calls = {
      parseDesign: () => b.parseDesign(text),
      massProperties: () => b.massProperties(text),
      simulate: () => b.simulate(text, { duration_s: 0.05 }),
      forces: () => b.forces(text),
      wingElements: () => b.wingElements(text, 4),
    };
    for (const [name, call] of Object.entries(calls)) {
      assert.throws(call, (e) => {
        assert.ok(e instanceof Error, `${file} via ${name}: threw ${e}`);
        assert.ok(
          e.message.startsWith(`${field}: `),
          `${file} via ${name}: "${e.message}" should name ${field}`,
        );
        return true;
      });
    }
  }
});

test('a design object is accepted like its text, and its errors name the field too', async () => {
  const b = await bamboo();
  const design = JSON.parse(classic());
  assert.deepEqual(b.massProperties(design), b.massProperties(classic()));
  design.wings[0].mounting_angle_deg = 'steep';
  assert.throws(() => b.simulate(design), /^Error: wings\[0\]\.mounting_angle_deg: /);
  design.wings[0].mounting_angle_deg = NaN; // JSON.stringify writes null
  assert.throws(() => b.massProperties(design), /^Error: wings\[0\]\.mounting_angle_deg: /);
  assert.throws(() => b.massProperties(42), TypeError);
});

test('the module keeps working after a refusal', async () => {
  const b = await bamboo();
  const before = b.massProperties(classic());
  for (let i = 0; i < 100; ++i) assert.throws(() => b.parseDesign('{"format": '));
  assert.deepEqual(b.massProperties(classic()), before);
});

test('simulate options are checked, naming the option', async () => {
  const b = await bamboo();
  const d = classic();
  assert.throws(() => b.simulate(d, { dt_s: 0 }), /^Error: dt_s: /);
  assert.throws(() => b.simulate(d, { dt_s: 'fast' }), /^Error: dt_s: not a finite number/);
  assert.throws(() => b.simulate(d, { duration_s: -1 }), /^Error: duration_s: /);
  assert.throws(
    () => b.simulate(d, { duration_s: 600, dt_s: 1e-5 }),
    /^Error: dt_s: too small for duration_s/,
  );
  assert.throws(() => b.simulate(d, { sample_interval_s: 20 }), /^Error: sample_interval_s: /);
  // the default spacing shrinks to a flight shorter than it; a given one must fit inside
  assert.equal(b.simulate(d, { duration_s: 0.005 }).t.at(-1), 0.005);
  assert.throws(() => b.simulate(d, { tilt_deg: 90 }), /^Error: tilt_deg: 90 is outside -89..89/);
  assert.throws(() => b.simulate(d, { elements_per_wing: 2.5 }), /^Error: elements_per_wing: /);
  assert.throws(() => b.simulate(d, { aerodynamics: 'no' }), /^Error: aerodynamics: /);
  assert.throws(() => b.simulate(d, { durration_s: 1 }), /^Error: simulate: unknown option durration_s/);
  assert.throws(() => b.forces(d, { velocity_m_s: [0, 1] }), /^Error: velocity_m_s: /);
  assert.throws(() => b.coefficients(Infinity, 1e4), /^Error: alpha_deg: /);
});

test('setAero with a bad file throws and keeps the previous model', async () => {
  const b = await bamboo();
  const aero = JSON.parse(defaultAero());
  const stronger = {
    ...aero,
    name: 'stronger plate',
    parameters: { ...aero.parameters, cl_max: 2.0, cd_normal: 4.0 },
  };
  const base = b.coefficients(30, 1e4);
  assert.equal(b.setAero(stronger).name, 'stronger plate');
  const strong = b.coefficients(30, 1e4);
  assert.ok(strong.cl > base.cl, 'the new model is in use');
  const flightStrong = b.simulate(classic(), { duration_s: 0.5 });

  const bad = [
    [{ ...aero, format: 'bamboo-copter-design' }, /^Error: format: /],
    [
      { ...aero, parameters: { ...aero.parameters, cl_max: 'big' } },
      /^Error: parameters\.cl_max: not a number/,
    ],
    ['{"format": "bamboo-copter-aero", ', /^Error: json: /],
  ];
  for (const [file, message] of bad) {
    assert.throws(() => b.setAero(file), message);
    assert.deepEqual(b.coefficients(30, 1e4), strong, 'the previous model stays');
    assert.equal(b.aeroInfo().name, 'stronger plate');
  }
  assert.deepEqual(
    Array.from(b.simulate(classic(), { duration_s: 0.5 }).height_m),
    Array.from(flightStrong.height_m),
  );

  assert.equal(b.setAero(null).name, aero.name);
  assert.deepEqual(b.coefficients(30, 1e4), base, 'null restores the default');
  b.setAero(defaultAero());
  assert.deepEqual(b.coefficients(30, 1e4), base, 'the shipped file is the default model');
});
