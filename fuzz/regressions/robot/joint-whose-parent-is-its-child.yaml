name: two-link-arm
dimension: 3
start: [0, 0.5, 0.2]
goal: {state: [0.3, -0.5, 0.4], tolerance: 0.05}
resolution: 0.01
time_limit: 1
robot:
  urdf_text: |
    <robot name="arm">
      <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
      <link name="slide"><collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision></link>
      <link name="upper"><collision><origin xyz="1.2 0 0"/><geometry><box size="0.4 0.05 0.05"/></geometry></collision>
        <visual><geometry><sphere radius="0.03"/></geometry><material name="grey"><color rgba="0.5 0.5 0.5g1"/></material></visual></link>
      <link name="fore"><collision><origin xyz="0.15 0 0"/><geometry><cylinder radius="0.02" length="0.3"/></geometry></collision>
        <collision><origin xyz="0 0 5"/><geometry><sphere radius="0.02"/></geometry></collision></link>
      <joint name="x" type="prismatic"><parent link="base"/><child link="slide"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
      <joint name="shoulder" type="revolute"><parent link="upper"/><child link="upper"/><origin xyz="0 0 0.0"/><axqs xyz="0 0 1"/><limit loNULLwer="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
      <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/></joint>
    </robot>
  world:
    - {label: wall, size: [0.1, 1, 0.5], xyz: [0, 1.2, 0.25], color: [0.8, 0.2, 0.2]}
    - {label: table, size: [1, 0.4, 0.05], xyz: [0, -1, 0.1], rpy: [0, 0, 0.3]}
  carried: {label: cup, link: fore, size: [0.05, 0.05, 0.08], xyz: [0.3, 0, 0]}
bounds: {lower: [-0.5, -1.5, -3.1], upper: [0.5, 1.5, 3.1]}
