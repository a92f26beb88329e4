<?xml version="1.0"?>
<!-- A settled state written by hsm settle; not to be edited. -->
<hsm_state version="1" fingerprint="a502dd326d92859c" model="" time="0" method="dynamic" settle_time="1.9000000000000001" scenario="examples/scenarios/nbdl-frontal-15g-hill.xml" nq="59" nu="51" nz="156">
  <q>
      0.99000773881996751 2.6910268289377322e-12 -0.14101303867586384 1.9226796893503738e-12 0.026995288513271196 8.9676555376644098e-13
      -0.53357910088544747 0.9915526393493419 2.6760707938939963e-12 -0.12970490974142607 1.8027477990819623e-12 -0.022787651612058351
      3.64047754485394e-13 -0.4688020193838916 0.99152239754375948 2.8416901904130251e-12 -0.12993588898847608 6.2602855505680134e-13
      -0.023249939066172894 3.075803311502867e-13 -0.45471652270385682 0.99276383351848863 2.2700162399891172e-12 -0.12008318314782657
      5.3776660712223015e-13 -0.02690856756891126 2.1374070412990288e-13 -0.44011624021567414 0.99387827314808708 1.7657734348518409e-12
      -0.11048066878278495 4.1307221576436256e-13 -0.032892593257273763 1.3733467358452341e-13 -0.42535684900425169 0.99586051758198257
      1.188785607499886e-12 -0.090894606525735291 2.8048080462399944e-13 -0.040370864481065846 6.6881493451480183e-14 -0.40689504731663934
      0.99830361273701318 7.8026875144653982e-13 -0.0582228200736363 2.22291801460457e-13 -0.047668970732526676 2.5376789233445937e-14
      -0.38977258764916067 0.99949253002208038 3.5213091971676038e-13 -0.031854080774505952 1.2051719844663004e-13 -0.053585589056130284
      6.2826707967779874e-15 -0.37416319837376633 0 0 3.7010271575547972e-18
    </q>
  <u>
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 0 0 0 0
      0 0 -7.9338222870354899e-16
    </u>
  <z>
      0 0 0 0 0 0
      0 0 0.032961270605970427 0.032961270586613578 0 0
      0.010000000460773173 0 0.010000000460773173 0 0.010000000112325573 0
      0.010000000112325573 0 0.010000000026518146 0 0.010000000026518146 0
      0.010000000119146162 0 0.010000000119146162 0 0.01 0
      0.01 0 0.010000000004506548 0 0.010000000004506548 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01000000000718132 0
      0.01000000000718132 0 0.010000000057606151 0 0.010000000057606151 0
      0.024602211793932981 0 0.024602211794858112 0 0.037915158083903687 0
      0.037915158086277295 0 0.010000000142376689 0 0.010000000142376689 0
      0.010000000127610377 0 0.010000000127610377 0 0.010000000000113292 0
      0.010000000000113292 0 0.01 0 0.01 0
      0.013003279570295428 0 0.013003279572437628 0 0.017046275745861664 0
      0.017046275746565694 0 0.01 0 0.01 0
      0.010000000050133601 0 0.010000000050133601 0 0.010000015583568148 0
      0.010000015583568191 0 0.010000003161756298 0 0.010000003161756298 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.010000005234655829 0 0.010000005234655829 0 0.044162711276741623 0
      0.044162711278036032 0 0.050088921258579826 0 0.050088921259264743 0
      0.037760560409420926 0 0.037760560410663661 0 0.034336221320848889 0
      0.03433622132241082 0 0.013349850048870633 0 0.013349850049434182 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
    </z>
  <muscle name="Geniohyoid R" passive="false" hold_stimulus="0.010000000460773173" control_length="0.040058036656511753"/>
  <muscle name="Geniohyoid L" passive="false" hold_stimulus="0.010000000460773173" control_length="0.040058036656516423"/>
  <muscle name="Mylohyoid_Ant R" passive="false" hold_stimulus="0.010000000112325573" control_length="0.021848666803346409"/>
  <muscle name="Mylohyoid_Ant L" passive="false" hold_stimulus="0.010000000112325573" control_length="0.021848666803322241"/>
  <muscle name="Mylohyoid_Post R" passive="false" hold_stimulus="0.010000000026518146" control_length="0.041284611608910178"/>
  <muscle name="Mylohyoid_Post L" passive="false" hold_stimulus="0.010000000026518146" control_length="0.041284611608901671"/>
  <muscle name="Omo_hyoid R" passive="false" hold_stimulus="0.010000000119146162" control_length="0.05965896138097361"/>
  <muscle name="Omo_hyoid L" passive="false" hold_stimulus="0.010000000119146162" control_length="0.059658961381191283"/>
  <muscle name="SternoThyroid R" passive="false" hold_stimulus="0.01" control_length="0.077380649993005257"/>
  <muscle name="SternoThyroid L" passive="false" hold_stimulus="0.01" control_length="0.077380649993128103"/>
  <muscle name="Sterno_hyoid R" passive="false" hold_stimulus="0.010000000004506548" control_length="0.092881733538211969"/>
  <muscle name="Sterno_hyoid L" passive="false" hold_stimulus="0.010000000004506548" control_length="0.092881733538300273"/>
  <muscle name="Stylohyoid_Med R" passive="false" hold_stimulus="0.01" control_length="0.061644148915817043"/>
  <muscle name="Stylohyoid_Med L" passive="false" hold_stimulus="0.01" control_length="0.061644148915814115"/>
  <muscle name="Stylohyoid_Lat R" passive="false" hold_stimulus="0.01" control_length="0.067565907557894114"/>
  <muscle name="Stylohyoid_Lat L" passive="false" hold_stimulus="0.01" control_length="0.06756590755789102"/>
  <muscle name="cleid_mast R" passive="false" hold_stimulus="0.01" control_length="0.14566601226289358"/>
  <muscle name="cleid_mast L" passive="false" hold_stimulus="0.01" control_length="0.14566601226342399"/>
  <muscle name="cleid_occ R" passive="false" hold_stimulus="0.01" control_length="0.17222724103133208"/>
  <muscle name="cleid_occ L" passive="false" hold_stimulus="0.01" control_length="0.1722272410317868"/>
  <muscle name="digastric_ant R" passive="false" hold_stimulus="0.01000000000718132" control_length="0.013716863534198714"/>
  <muscle name="digastric_ant L" passive="false" hold_stimulus="0.01000000000718132" control_length="0.013716863534187938"/>
  <muscle name="digastric_post R" passive="false" hold_stimulus="0.010000000057606151" control_length="0.053741710318467653"/>
  <muscle name="digastric_post L" passive="false" hold_stimulus="0.010000000057606151" control_length="0.053741710318424424"/>
  <muscle name="iliocost_cerv_c5rib R" passive="false" hold_stimulus="0.024602211793932981" control_length="0.10788008773138028"/>
  <muscle name="iliocost_cerv_c5rib L" passive="false" hold_stimulus="0.024602211794858112" control_length="0.10788008773153407"/>
  <muscle name="levator_scap R" passive="false" hold_stimulus="0.037915158083903687" control_length="0.13433834549405546"/>
  <muscle name="levator_scap L" passive="false" hold_stimulus="0.037915158086277295" control_length="0.13433834549451495"/>
  <muscle name="long_cap_sklc4 R" passive="false" hold_stimulus="0.010000000142376689" control_length="0.075456829492705907"/>
  <muscle name="long_cap_sklc4 L" passive="false" hold_stimulus="0.010000000142376689" control_length="0.07545682949284388"/>
  <muscle name="long_col_c1c5 R" passive="false" hold_stimulus="0.010000000127610377" control_length="0.070048994872328463"/>
  <muscle name="long_col_c1c5 L" passive="false" hold_stimulus="0.010000000127610377" control_length="0.070048994872498063"/>
  <muscle name="long_col_c1thx R" passive="false" hold_stimulus="0.010000000000113292" control_length="0.17012623465378679"/>
  <muscle name="long_col_c1thx L" passive="false" hold_stimulus="0.010000000000113292" control_length="0.17012623465383669"/>
  <muscle name="long_col_c5thx R" passive="false" hold_stimulus="0.01" control_length="0.10839317330977312"/>
  <muscle name="long_col_c5thx L" passive="false" hold_stimulus="0.01" control_length="0.10839317330987067"/>
  <muscle name="longissi_cap_sklc6 R" passive="false" hold_stimulus="0.013003279570295428" control_length="0.098272682238862694"/>
  <muscle name="longissi_cap_sklc6 L" passive="false" hold_stimulus="0.013003279572437628" control_length="0.098272682239156015"/>
  <muscle name="longissi_cerv_c4thx R" passive="false" hold_stimulus="0.017046275745861664" control_length="0.17517769246997963"/>
  <muscle name="longissi_cerv_c4thx L" passive="false" hold_stimulus="0.017046275746565694" control_length="0.17517769247016846"/>
  <muscle name="obl_cap_inf R" passive="false" hold_stimulus="0.01" control_length="0.052694313032352273"/>
  <muscle name="obl_cap_inf L" passive="false" hold_stimulus="0.01" control_length="0.05269431303248736"/>
  <muscle name="obl_cap_sup R" passive="false" hold_stimulus="0.010000000050133601" control_length="0.044137799384813513"/>
  <muscle name="obl_cap_sup L" passive="false" hold_stimulus="0.010000000050133601" control_length="0.04413779938479194"/>
  <muscle name="rectcap_post_maj R" passive="false" hold_stimulus="0.010000015583568148" control_length="0.05554617952989159"/>
  <muscle name="rectcap_post_maj L" passive="false" hold_stimulus="0.010000015583568191" control_length="0.055546179529971353"/>
  <muscle name="rectcap_post_min R" passive="false" hold_stimulus="0.010000003161756298" control_length="0.034278661075808334"/>
  <muscle name="rectcap_post_min L" passive="false" hold_stimulus="0.010000003161756298" control_length="0.034278661075812997"/>
  <muscle name="scalenus_ant R" passive="false" hold_stimulus="0.01" control_length="0.097162858979049888"/>
  <muscle name="scalenus_ant L" passive="false" hold_stimulus="0.01" control_length="0.097162858979287198"/>
  <muscle name="scalenus_med R" passive="false" hold_stimulus="0.01" control_length="0.10954744418499204"/>
  <muscle name="scalenus_med L" passive="false" hold_stimulus="0.01" control_length="0.10954744418533187"/>
  <muscle name="scalenus_post R" passive="false" hold_stimulus="0.01" control_length="0.13013581923749262"/>
  <muscle name="scalenus_post L" passive="false" hold_stimulus="0.01" control_length="0.13013581923768772"/>
  <muscle name="semi_cap_sklc5 R" passive="false" hold_stimulus="0.010000005234655829" control_length="0.10710406330108593"/>
  <muscle name="semi_cap_sklc5 L" passive="false" hold_stimulus="0.010000005234655829" control_length="0.10710406330114805"/>
  <muscle name="semi_cap_sklthx R" passive="false" hold_stimulus="0.044162711276741623" control_length="0.14353230602056821"/>
  <muscle name="semi_cap_sklthx L" passive="false" hold_stimulus="0.044162711278036032" control_length="0.14353230602079756"/>
  <muscle name="semi_cerv_c3thx R" passive="false" hold_stimulus="0.050088921258579826" control_length="0.095022780611059524"/>
  <muscle name="semi_cerv_c3thx L" passive="false" hold_stimulus="0.050088921259264743" control_length="0.095022780611153351"/>
  <muscle name="splen_cap_sklc6 R" passive="false" hold_stimulus="0.037760560409420926" control_length="0.12046803079033369"/>
  <muscle name="splen_cap_sklc6 L" passive="false" hold_stimulus="0.037760560410663661" control_length="0.1204680307905607"/>
  <muscle name="splen_cap_sklthx R" passive="false" hold_stimulus="0.034336221320848889" control_length="0.17938168146685982"/>
  <muscle name="splen_cap_sklthx L" passive="false" hold_stimulus="0.03433622132241082" control_length="0.17938168146725575"/>
  <muscle name="splen_cerv_c3thx R" passive="false" hold_stimulus="0.013349850048870633" control_length="0.20681362447424531"/>
  <muscle name="splen_cerv_c3thx L" passive="false" hold_stimulus="0.013349850049434182" control_length="0.20681362447442089"/>
  <muscle name="stern_mast R" passive="false" hold_stimulus="0.01" control_length="0.16850047006575966"/>
  <muscle name="stern_mast L" passive="false" hold_stimulus="0.01" control_length="0.16850047006598357"/>
  <muscle name="trap_acr R" passive="false" hold_stimulus="0.01" control_length="0.17333001699417291"/>
  <muscle name="trap_acr L" passive="false" hold_stimulus="0.01" control_length="0.1733300169941816"/>
  <muscle name="trap_cl R" passive="false" hold_stimulus="0.01" control_length="0.19986291656906022"/>
  <muscle name="trap_cl L" passive="false" hold_stimulus="0.01" control_length="0.19986291656951513"/>
</hsm_state>
