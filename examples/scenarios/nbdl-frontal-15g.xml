<?xml version="1.0"?>
<!-- The HCSM in the NBDL -15 Gx frontal volunteer sled tests (Ewing & Thomas 1972): T1 welded to a
     massless frame driven by the mean of the 7 runs' T1 x and z acceleration (lab axes) and T1
     rotation about y, all CFC 60 (docs/nbdl-inputs.md).
     Start from the settled state made by
         hsm settle examples/scenarios/nbdl-frontal-15g.xml -o models/hcsm-settled.xml
     and compare with the volunteers:
         hsm run examples/scenarios/nbdl-frontal-15g.xml -o out/nbdl
         python3 examples/scenarios/nbdl/compare.py out/nbdl
     docs/validation.md has the results. -->
<hsm version="1">
  <include file="../../models/hcsm.xml"/>
  <environment>
    <frame name="T1 mount">
      <translation direction="1 0 0">
        <forcing shape="user" type="acceleration" file="nbdl/t1_ax_mean.csv" cfc="60"/>
      </translation>
      <!-- t1_az_*.csv is already in model z (down) = -NBDL z: no sign here -->
      <translation direction="0 0 1">
        <forcing shape="user" type="acceleration" file="nbdl/t1_az_mean.csv" cfc="60"/>
      </translation>
      <!-- the rotation centre is T1's centre of mass: that point follows the measured x and z accelerations -->
      <rotation axis="0 1 0" center="-0.060956 0 -0.35602">
        <forcing shape="user" type="position" file="nbdl/t1_ry_mean.csv" cfc="60" extrapolation="hold"/>
      </rotation>
    </frame>
    <weld name="T1 on its mount" body="T1" frame="T1 mount"/>
  </environment>
  <simulation end="0.299" print_interval="0.0005" rows="interpolated" initial_state="../../models/hcsm-settled.xml">
    <settle max_time="6"/>
    <gravity g="1"/>
    <!-- the volunteers' mean +- 1 SD, drawn over these channels in the run report (hsm run --report) -->
    <corridor element="Head" quantity="acceleration.x" file="nbdl/corridor_head_ax.csv" label="NBDL volunteers, mean &#177; 1 SD (7 runs)"
              source="Ewing &amp; Thomas 1972, NAMRL Monograph 21; NHTSA Biomechanics Test Database"/>
    <corridor element="Head" quantity="acceleration.z" file="nbdl/corridor_head_az.csv" label="NBDL volunteers, mean &#177; 1 SD (7 runs)"
              source="Ewing &amp; Thomas 1972, NAMRL Monograph 21; NHTSA Biomechanics Test Database"/>
    <corridor element="Head" quantity="angular_acceleration.y" file="nbdl/corridor_head_alpha.csv" label="NBDL volunteers, mean &#177; 1 SD (7 runs)"
              source="Ewing &amp; Thomas 1972, NAMRL Monograph 21; NHTSA Biomechanics Test Database"/>
    <corridor element="Head" quantity="orientation.pitch" file="nbdl/corridor_head_pitch.csv" baseline="start"
              label="NBDL volunteers, mean &#177; 1 SD (7 runs), change from the start"
              source="Ewing &amp; Thomas 1972, NAMRL Monograph 21; NHTSA Biomechanics Test Database"/>
  </simulation>
</hsm>
