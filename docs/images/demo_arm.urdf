<?xml version="1.0"?>
<robot name="demo_arm">
<material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>
<link name="base"><visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.1" length="0.1"/></geometry><material name="grey"><color rgba="0.4 0.4 0.45 1"/></material></visual></link>
<link name="l1"><inertial><origin xyz="0 0 0.15"/><mass value="3"/><inertia ixx="0.03" iyy="0.03" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry><material name="orange"/></visual></link>
<link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.002" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.06 0.06"/></geometry><material name="orange"/></visual></link>
<link name="l3"><inertial><origin xyz="0.15 0 0"/><mass value="1"/><inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></visual><visual><origin xyz="0.3 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="red"><color rgba="0.9 0.1 0.1 1"/></material></visual></link>
<link name="tool0"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 -1 0"/><limit lower="-2" upper="2" effort="100" velocity="3"/></joint>
<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.4 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="3"/></joint>
<joint name="tool" type="fixed"><parent link="l3"/><child link="tool0"/><origin xyz="0.3 0 0"/></joint>
</robot>
