<?xml version="1.0"?>
<!-- A settled state written by hsm settle; not to be edited. -->
<hsm_state version="1" fingerprint="32d683a4c6c1613d" model="" time="0" method="dynamic" settle_time="1.9399999999999999" scenario="examples/scenarios/nbdl-frontal-15g-hill.xml" nq="59" nu="51" nz="156">
  <q>
      0.98418797538827807 -1.6656737142308559e-05 -0.17712715413368793 -9.6142571819731307e-06 0.040634854660160563 -5.5443558286896094e-06
      -0.52706826405616747 0.98552409273860608 -1.9231294036836606e-05 -0.16953543115385142 -1.0242573196635253e-05 -0.013845027332400079
      -2.3480331192017317e-06 -0.46623927259590997 0.98466473204830907 -1.5498303678732354e-05 -0.17445734498897922 -3.652258511782958e-06
      -0.015623885042327897 -1.5827980409522442e-06 -0.45238811582358984 0.98693436901980547 -1.3045686041726386e-05 -0.16112278271115468
      -2.9398337154441826e-06 -0.020708311016136093 -1.0610113290113181e-06 -0.43819288903807246 0.98857212114388204 -1.065065926740809e-05
      -0.15074866903277587 -2.0444421048785258e-06 -0.02807604562478188 -6.1497443819421816e-07 -0.42405077798285057 0.99179824999899391
      -7.3056658559554647e-06 -0.1278132669445271 -8.6139338599505488e-07 -0.037325195148798722 -2.0799349676992135e-07 -0.40634194685352543
      0.99602651812196785 -3.5248475594293567e-06 -0.089057145783030117 -4.2368125326123522e-07 -0.046074317616366857 6.0702515429487366e-10
      -0.38977035278653122 0.99880415676696188 -3.8064826879092874e-07 -0.048890249186174184 1.7268827204014526e-07 -0.052977249985992438
      2.7451142940929045e-08 -0.37425524812187849 0 0 3.7010271575547972e-18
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
      0.029252914443877454 0.029391782377652276 0.11479862795558715 0.1148867330336133 0.011876063112273405 0.011960336851020492
      0.010000000603615174 0 0.010000000603615174 0 0.010000000144910412 0
      0.010000000144910412 0 0.010000000037547576 0 0.010000000037547576 0
      0.01000000013316737 0 0.01000000013316737 0 0.010000000002904774 0
      0.010000000002904774 0 0.010000000031263025 0 0.010000000031263025 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.010000000018679983 0
      0.010000000018679983 0 0.010000000063838999 0 0.010000000063838999 0
      0.036641462872148103 0 0.03663767027689363 0 0.053132137692565459 0
      0.053122225088563603 0 0.01000000016396816 0 0.01000000016396816 0
      0.010000000173418282 0 0.010000000173418282 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.012513780991604511 0 0.012504469139260394 0 0.024743009114619869 0
      0.024739717067447257 0 0.01 0 0.01 0
      0.010000000045113389 0 0.010000000045113389 0 0.010000003502434178 0
      0.010000003502434221 0 0.010000000196188191 0 0.010000000196188191 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.010000001990465393 0 0.010000001990465383 0 0.053510602268482386 0
      0.053504166376497332 0 0.067309747884025314 0 0.067306902084842982 0
      0.040342234208545782 0 0.040338032843185462 0 0.043374180783335978 0
      0.043367800760098142 0 0.018046248933797814 0 0.018043580308074753 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.010000000014555857 0 0.010000000014555857 0
    </z>
  <muscle name="Geniohyoid R" passive="false" hold_stimulus="0.010000000603615174" control_length="0.040602030681180894"/>
  <muscle name="Geniohyoid L" passive="false" hold_stimulus="0.010000000603615174" control_length="0.040601960560641019"/>
  <muscle name="Mylohyoid_Ant R" passive="false" hold_stimulus="0.010000000144910412" control_length="0.02212816278321892"/>
  <muscle name="Mylohyoid_Ant L" passive="false" hold_stimulus="0.010000000144910412" control_length="0.022128772567543448"/>
  <muscle name="Mylohyoid_Post R" passive="false" hold_stimulus="0.010000000037547576" control_length="0.041581108822065227"/>
  <muscle name="Mylohyoid_Post L" passive="false" hold_stimulus="0.010000000037547576" control_length="0.04158158947431638"/>
  <muscle name="Omo_hyoid R" passive="false" hold_stimulus="0.01000000013316737" control_length="0.058822362916523652"/>
  <muscle name="Omo_hyoid L" passive="false" hold_stimulus="0.01000000013316737" control_length="0.058821337137999155"/>
  <muscle name="SternoThyroid R" passive="false" hold_stimulus="0.010000000002904774" control_length="0.073705693843344591"/>
  <muscle name="SternoThyroid L" passive="false" hold_stimulus="0.010000000002904774" control_length="0.073705002343642093"/>
  <muscle name="Sterno_hyoid R" passive="false" hold_stimulus="0.010000000031263025" control_length="0.088641992995870195"/>
  <muscle name="Sterno_hyoid L" passive="false" hold_stimulus="0.010000000031263025" control_length="0.08864155545473279"/>
  <muscle name="Stylohyoid_Med R" passive="false" hold_stimulus="0.01" control_length="0.061716555503187241"/>
  <muscle name="Stylohyoid_Med L" passive="false" hold_stimulus="0.01" control_length="0.061716931339641554"/>
  <muscle name="Stylohyoid_Lat R" passive="false" hold_stimulus="0.01" control_length="0.067635832225780498"/>
  <muscle name="Stylohyoid_Lat L" passive="false" hold_stimulus="0.01" control_length="0.067636205777113836"/>
  <muscle name="cleid_mast R" passive="false" hold_stimulus="0.01" control_length="0.14186791241557939"/>
  <muscle name="cleid_mast L" passive="false" hold_stimulus="0.01" control_length="0.1418644328068977"/>
  <muscle name="cleid_occ R" passive="false" hold_stimulus="0.01" control_length="0.16850375662698572"/>
  <muscle name="cleid_occ L" passive="false" hold_stimulus="0.01" control_length="0.16850067326989313"/>
  <muscle name="digastric_ant R" passive="false" hold_stimulus="0.010000000018679983" control_length="0.013835410418421554"/>
  <muscle name="digastric_ant L" passive="false" hold_stimulus="0.010000000018679983" control_length="0.013836070459648521"/>
  <muscle name="digastric_post R" passive="false" hold_stimulus="0.010000000063838999" control_length="0.053510078248226442"/>
  <muscle name="digastric_post L" passive="false" hold_stimulus="0.010000000063838999" control_length="0.053510348750004752"/>
  <muscle name="iliocost_cerv_c5rib R" passive="false" hold_stimulus="0.036641462872148103" control_length="0.11035077896969578"/>
  <muscle name="iliocost_cerv_c5rib L" passive="false" hold_stimulus="0.03663767027689363" control_length="0.11034999270762844"/>
  <muscle name="levator_scap R" passive="false" hold_stimulus="0.053132137692565459" control_length="0.13812722777225259"/>
  <muscle name="levator_scap L" passive="false" hold_stimulus="0.053122225088563603" control_length="0.13812481188336176"/>
  <muscle name="long_cap_sklc4 R" passive="false" hold_stimulus="0.01000000016396816" control_length="0.075779190879363897"/>
  <muscle name="long_cap_sklc4 L" passive="false" hold_stimulus="0.01000000016396816" control_length="0.075778199378217712"/>
  <muscle name="long_col_c1c5 R" passive="false" hold_stimulus="0.010000000173418282" control_length="0.07030811629854368"/>
  <muscle name="long_col_c1c5 L" passive="false" hold_stimulus="0.010000000173418282" control_length="0.070306791616339376"/>
  <muscle name="long_col_c1thx R" passive="false" hold_stimulus="0.01" control_length="0.16891845348312812"/>
  <muscle name="long_col_c1thx L" passive="false" hold_stimulus="0.01" control_length="0.16891808742989034"/>
  <muscle name="long_col_c5thx R" passive="false" hold_stimulus="0.01" control_length="0.10809466837473929"/>
  <muscle name="long_col_c5thx L" passive="false" hold_stimulus="0.01" control_length="0.10809401303408403"/>
  <muscle name="longissi_cap_sklc6 R" passive="false" hold_stimulus="0.012513780991604511" control_length="0.098172687740389314"/>
  <muscle name="longissi_cap_sklc6 L" passive="false" hold_stimulus="0.012504469139260394" control_length="0.098170896907789476"/>
  <muscle name="longissi_cerv_c4thx R" passive="false" hold_stimulus="0.024743009114619869" control_length="0.17777861125469102"/>
  <muscle name="longissi_cerv_c4thx L" passive="false" hold_stimulus="0.024739717067447257" control_length="0.17777751559515309"/>
  <muscle name="obl_cap_inf R" passive="false" hold_stimulus="0.01" control_length="0.052677457334505899"/>
  <muscle name="obl_cap_inf L" passive="false" hold_stimulus="0.01" control_length="0.052676976695144241"/>
  <muscle name="obl_cap_sup R" passive="false" hold_stimulus="0.010000000045113389" control_length="0.044000170414680545"/>
  <muscle name="obl_cap_sup L" passive="false" hold_stimulus="0.010000000045113389" control_length="0.044000371164345548"/>
  <muscle name="rectcap_post_maj R" passive="false" hold_stimulus="0.010000003502434178" control_length="0.054694224005258876"/>
  <muscle name="rectcap_post_maj L" passive="false" hold_stimulus="0.010000003502434221" control_length="0.05469415549481637"/>
  <muscle name="rectcap_post_min R" passive="false" hold_stimulus="0.010000000196188191" control_length="0.033953276308550141"/>
  <muscle name="rectcap_post_min L" passive="false" hold_stimulus="0.010000000196188191" control_length="0.033953353818657307"/>
  <muscle name="scalenus_ant R" passive="false" hold_stimulus="0.01" control_length="0.095263830987687426"/>
  <muscle name="scalenus_ant L" passive="false" hold_stimulus="0.01" control_length="0.095262522724213886"/>
  <muscle name="scalenus_med R" passive="false" hold_stimulus="0.01" control_length="0.1085023949184855"/>
  <muscle name="scalenus_med L" passive="false" hold_stimulus="0.01" control_length="0.10850054375551026"/>
  <muscle name="scalenus_post R" passive="false" hold_stimulus="0.01" control_length="0.12968225232541944"/>
  <muscle name="scalenus_post L" passive="false" hold_stimulus="0.01" control_length="0.1296812863483901"/>
  <muscle name="semi_cap_sklc5 R" passive="false" hold_stimulus="0.010000001990465393" control_length="0.10618469535479635"/>
  <muscle name="semi_cap_sklc5 L" passive="false" hold_stimulus="0.010000001990465383" control_length="0.10618415715797322"/>
  <muscle name="semi_cap_sklthx R" passive="false" hold_stimulus="0.053510602268482386" control_length="0.1459796689183894"/>
  <muscle name="semi_cap_sklthx L" passive="false" hold_stimulus="0.053504166376497332" control_length="0.14597805330427868"/>
  <muscle name="semi_cerv_c3thx R" passive="false" hold_stimulus="0.067309747884025314" control_length="0.097984413349783805"/>
  <muscle name="semi_cerv_c3thx L" passive="false" hold_stimulus="0.067306902084842982" control_length="0.097983940591167759"/>
  <muscle name="splen_cap_sklc6 R" passive="false" hold_stimulus="0.040342234208545782" control_length="0.12103170342415531"/>
  <muscle name="splen_cap_sklc6 L" passive="false" hold_stimulus="0.040338032843185462" control_length="0.12103065012224143"/>
  <muscle name="splen_cap_sklthx R" passive="false" hold_stimulus="0.043374180783335978" control_length="0.18240210478255922"/>
  <muscle name="splen_cap_sklthx L" passive="false" hold_stimulus="0.043367800760098142" control_length="0.18239988774129021"/>
  <muscle name="splen_cerv_c3thx R" passive="false" hold_stimulus="0.018046248933797814" control_length="0.20869940556564154"/>
  <muscle name="splen_cerv_c3thx L" passive="false" hold_stimulus="0.018043580308074753" control_length="0.20869836805513745"/>
  <muscle name="stern_mast R" passive="false" hold_stimulus="0.01" control_length="0.16477351238099455"/>
  <muscle name="stern_mast L" passive="false" hold_stimulus="0.01" control_length="0.1647720730881356"/>
  <muscle name="trap_acr R" passive="false" hold_stimulus="0.01" control_length="0.17334660293781098"/>
  <muscle name="trap_acr L" passive="false" hold_stimulus="0.01" control_length="0.17334660251523193"/>
  <muscle name="trap_cl R" passive="false" hold_stimulus="0.010000000014555857" control_length="0.19802180214290505"/>
  <muscle name="trap_cl L" passive="false" hold_stimulus="0.010000000014555857" control_length="0.19801832581384632"/>
</hsm_state>
