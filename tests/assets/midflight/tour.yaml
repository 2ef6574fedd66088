name: 'AC14-FZK-Haus: midpoints'
start: floor0-02_floor0-03
floors:
  floor0:
    name: Ground floor
    z: 0
    plan: ../../../assets/house/plans/floor0.png
    extent: [-0.5, -0.5, 12.5, 10.5]
  floor1:
    name: Floor 1
    z: 2.7
    plan: ../../../assets/house/plans/floor1.png
    extent: [-1, -0.5, 13, 10.5]
opened: [IfcDoor_Haustuer_2jTRqchjf7oB0yhQ6462T0, IfcDoor_Terrassentuer_1M$gxUrX1Fiwe3P64ww7U5, IfcDoor_Innentuer-2_0pGAjlJMP3ifYPATVF5xAR,
  IfcDoor_Innentuer-3_2qiPPF3FrF8OIqfrKiSUqm, IfcDoor_Innentuer-1_1Oms875aH3Wg$9l65H2ZGw]
nodes:
- id: floor0-02_floor0-03
  position: [4, 1, 1.6]
  floor: floor0
  faces: nodes/floor0-02_floor0-03/{face}.jpg
  depth: nodes/floor0-02_floor0-03/{face}.depth.exr
- id: floor0-13_floor0-20
  position: [2, 6, 1.6]
  floor: floor0
  faces: nodes/floor0-13_floor0-20/{face}.jpg
  depth: nodes/floor0-13_floor0-20/{face}.depth.exr
- id: floor0-30_floor0-21
  position: [5.25, 6.25, 1.6]
  floor: floor0
  faces: nodes/floor0-30_floor0-21/{face}.jpg
  depth: nodes/floor0-30_floor0-21/{face}.depth.exr
- id: floor0-15_floor0-10
  position: [6, 4, 1.6]
  floor: floor0
  faces: nodes/floor0-15_floor0-10/{face}.jpg
  depth: nodes/floor0-15_floor0-10/{face}.depth.exr
- id: floor1-02_floor1-03
  position: [4, 3, 4.3]
  floor: floor1
  faces: nodes/floor1-02_floor1-03/{face}.jpg
  depth: nodes/floor1-02_floor1-03/{face}.depth.exr
- id: floor1-07_floor1-04
  position: [6, 4, 4.3]
  floor: floor1
  faces: nodes/floor1-07_floor1-04/{face}.jpg
  depth: nodes/floor1-07_floor1-04/{face}.depth.exr
- id: floor1-09_floor1-15
  position: [9, 6, 4.3]
  floor: floor1
  faces: nodes/floor1-09_floor1-15/{face}.jpg
  depth: nodes/floor1-09_floor1-15/{face}.depth.exr
- id: floor1-05_floor1-11
  position: [1, 6, 4.3]
  floor: floor1
  faces: nodes/floor1-05_floor1-11/{face}.jpg
  depth: nodes/floor1-05_floor1-11/{face}.depth.exr
