articula: 1
figure:
  links:
    - name: base
      k00: 1
      k01: 1
      k02: 1
      k03: 1
      k04: 1
      k05: 1
      k06: 1
      k07: 1
      k08: 1
      k09: 1
      k10: 1
      k11: 1
      k12: 1
      k13: 1
      k14: 1
      k15: 1
      k16: 1
      k17: 1
      k18: 1
      k19: 1
      k20: 1
      k21: 1
      k22: 1
      k23: 1
      k24: 1
