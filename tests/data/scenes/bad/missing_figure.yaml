articula: 1
units: {length: m, angle: deg}
