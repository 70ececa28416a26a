# a map side in centimetres (2000 for 20 m)
name: base
map:
  resolution: 1.0
  size: [2000.0, 3.0]
  obstacles:
    - {center: [2.5, 2.7], size: [0.4, 0.2]}
objects:
  - {position: [1.6, 1.5]}
  - {position: [2.5, 1.7], size: 0.08, mass: 0.03}
start:
  left:  [0.6, 1.8, 0.0]
  right: [0.6, 1.2, 0.0]
goal:
  left:  [4.4, 1.8, 0.0]
  right: [4.4, 1.2, 0.0]
robot: {radius: 0.21}
net: {length: 1.45}
