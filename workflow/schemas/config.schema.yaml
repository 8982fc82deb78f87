$schema: "https://json-schema.org/draft/2020-12/schema"
description: graspstudy configuration
type: object
additionalProperties: false
properties:
  seed:
    type: integer
    minimum: 0
    default: 0
    description: the seed every random choice of the study derives from
