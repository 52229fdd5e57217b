$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  One scene (SPEC "Scene files"). The fixed keys are checked here before any job starts;
  chute_core.scene.load_scene checks the same ranges again for users of the packages, and
  the solver and DEM runner check their own sections (params, continuum, dem).
type: object
properties:
  name: {type: string, pattern: "^[A-Za-z0-9._-]+$", description: unique, used in paths}
  size_ratio: {type: number, minimum: 1, maximum: 10, description: "r = d_L / d_S (1: monodisperse)"}
  f_large: {type: number, minimum: 0, maximum: 1, description: "f_L^T, large volume among all solids"}
  angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  layer_height: {type: number, exclusiveMinimum: 0, description: settled layer height in small diameters}
  initial:
    description: "lnb | snb | mixed | list or string of L/S layers (bottom first) | {sigmoid: ...} | {profile_csv: PATH}"
    anyOf:
      - {type: string, pattern: "^(lnb|snb|mixed|[LSls]{2,})$"}
      - {type: array, minItems: 2, items: {type: string, enum: [L, S, l, s]}}
      - type: object
        required: [sigmoid]
        additionalProperties: false
        properties:
          sigmoid:
            type: object
            required: [y0, width, f_bottom, f_top]
            additionalProperties: false
            properties:
              y0: {type: number}
              width: {type: number, exclusiveMinimum: 0}
              f_bottom: {type: number, minimum: 0, maximum: 1}
              f_top: {type: number, minimum: 0, maximum: 1}
      - type: object
        required: [profile_csv]
        additionalProperties: false
        properties:
          profile_csv: {type: string}
  t_end: {type: number, exclusiveMinimum: 0}
  output_every: {type: number, exclusiveMinimum: 0}
  params: {type: object, description: overrides of closure parameters (SPEC names)}
  continuum: {type: [object, "null"], description: "present: run the model on this scene"}
  dem: {type: [object, "null"], description: "present: run DEM on this scene"}
required: [name, size_ratio, f_large, angle_deg, layer_height, initial, t_end, output_every]
