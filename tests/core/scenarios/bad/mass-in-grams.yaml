# an object mass in grams (30000 where 0.03 kg was meant)
name: base
map:
  resolution: 0.05
  size: [5.0, 3.0]
  obstacles:
    - {center: [2.5, 2.7], size: [0.4, 0.2]}
objects:
  - {position: [1.6, 1.5]}
  - {position: [2.5, 1.7], size: 0.08, mass: 30000}
start:
  left:  [0.6, 1.8, 0.0]
  right: [0.6, 1.2, 0.0]
goal:
  left:  [4.4, 1.8, 0.0]
  right: [4.4, 1.2, 0.0]
robot: {radius: 0.21}
net: {length: 1.45}
