<?xml version="1.0"?>
<!-- A settled state written by hsm settle; not to be edited. -->
<hsm_state version="1" fingerprint="953f7316aefc4075" model="" time="0" method="dynamic" settle_time="1.95" scenario="examples/scenarios/nbdl-frontal-15g-hill.xml" nq="59" nu="51" nz="156">
  <q>
      0.984177558167046 -1.7271806397966141e-05 -0.17718502641222345 -1.0818862007734067e-05 0.040630719605729462 -5.7994376967191304e-06
      -0.52706704040380359 0.98550513830068975 -2.0175775781339954e-05 -0.16964557758934892 -1.1521461319279596e-05 -0.013857427397454682
      -2.4073282494164807e-06 -0.46624635679934578 0.98463264207935908 -1.5852866944375213e-05 -0.17463836876292807 -3.9836160158626154e-06
      -0.015642049050894988 -1.5792115221795427e-06 -0.45239786422447714 0.98692607207367689 -1.2613061279641446e-05 -0.16117359623353414
      -3.2586353439089015e-06 -0.020738382225850383 -1.0405737541090482e-06 -0.43820585889988467 0.98856091098571652 -1.0194636613635789e-05
      -0.15082216422394515 -2.3692019133562093e-06 -0.028102952703867815 -6.0466114426316507e-07 -0.42406296640298102 0.99182842705547281
      -7.3458980321805289e-06 -0.12757888260851255 -1.031798997992783e-06 -0.037344916926431777 -2.1188053836975077e-07 -0.40634550262428137
      0.99603034846815508 -3.5868774515469829e-06 -0.089014296096752127 -5.3304971422920367e-07 -0.046075088086703714 -5.2945364825267009e-11
      -0.38976978734903506 0.99880498614170299 -4.0770170284698124e-07 -0.048873302086114852 1.2425702144303476e-07 -0.05297729242648324
      2.768820087679435e-08 -0.3742549210428775 0 0 3.7010271575547972e-18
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
      0.064227263935079382 0.064324332937837125 0.11692965552409629 0.11701525848409222 0 0
      0.010000000551841895 0 0.010000000551841895 0 0.010000000129393682 0
      0.010000000129393682 0 0.010000000033210004 0 0.010000000033210004 0
      0.010000000113710966 0 0.010000000113710966 0 0.010000000000729609 0
      0.010000000000729609 0 0.010000000024520022 0 0.010000000024520022 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.010000000016353643 0
      0.010000000016353643 0 0.010000000057401025 0 0.010000000057401025 0
      0.036559567169213832 0 0.036555939504005618 0 0.053124649442875933 0
      0.053114967795900823 0 0.010000000145758987 0 0.010000000145758987 0
      0.010000000152585755 0 0.010000000152585755 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.012541412860100463 0 0.012531961349583887 0 0.024721595461956188 0
      0.024718519510899088 0 0.01 0 0.01 0
      0.010000000039755324 0 0.010000000039755324 0 0.010000003038501274 0
      0.010000003038501624 0 0.010000000174590457 0 0.010000000174590457 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.01 0 0.01 0
      0.010000001786013391 0 0.010000001786013291 0 0.053543059480577575 0
      0.053537079497745187 0 0.067348983444773455 0 0.067346455647429415 0
      0.040386809803980996 0 0.040381790381500395 0 0.043381724316402394 0
      0.043374932951922206 0 0.018038530225207874 0 0.018036007577772208 0
      0.01 0 0.01 0 0.01 0
      0.01 0 0.010000000011590201 0 0.010000000011590201 0
    </z>
  <muscle name="Geniohyoid R" passive="false" hold_stimulus="0.010000000551841895" control_length="0.040609590997718423"/>
  <muscle name="Geniohyoid L" passive="false" hold_stimulus="0.010000000551841895" control_length="0.040609512201786976"/>
  <muscle name="Mylohyoid_Ant R" passive="false" hold_stimulus="0.010000000129393682" control_length="0.022132185478519813"/>
  <muscle name="Mylohyoid_Ant L" passive="false" hold_stimulus="0.010000000129393682" control_length="0.022132871503208962"/>
  <muscle name="Mylohyoid_Post R" passive="false" hold_stimulus="0.010000000033210004" control_length="0.041585267642280536"/>
  <muscle name="Mylohyoid_Post L" passive="false" hold_stimulus="0.010000000033210004" control_length="0.041585808909799481"/>
  <muscle name="Omo_hyoid R" passive="false" hold_stimulus="0.010000000113710966" control_length="0.058801584205218124"/>
  <muscle name="Omo_hyoid L" passive="false" hold_stimulus="0.010000000113710966" control_length="0.058800531630741601"/>
  <muscle name="SternoThyroid R" passive="false" hold_stimulus="0.010000000000729609" control_length="0.073707601474564732"/>
  <muscle name="SternoThyroid L" passive="false" hold_stimulus="0.010000000000729609" control_length="0.073706929127778639"/>
  <muscle name="Sterno_hyoid R" passive="false" hold_stimulus="0.010000000024520022" control_length="0.088634000820391121"/>
  <muscle name="Sterno_hyoid L" passive="false" hold_stimulus="0.010000000024520022" control_length="0.088633556860169008"/>
  <muscle name="Stylohyoid_Med R" passive="false" hold_stimulus="0.01" control_length="0.061717566474111217"/>
  <muscle name="Stylohyoid_Med L" passive="false" hold_stimulus="0.01" control_length="0.061717990002445558"/>
  <muscle name="Stylohyoid_Lat R" passive="false" hold_stimulus="0.01" control_length="0.067636810213622389"/>
  <muscle name="Stylohyoid_Lat L" passive="false" hold_stimulus="0.01" control_length="0.067637231173257775"/>
  <muscle name="cleid_mast R" passive="false" hold_stimulus="0.01" control_length="0.14187128966438389"/>
  <muscle name="cleid_mast L" passive="false" hold_stimulus="0.01" control_length="0.14186771539918536"/>
  <muscle name="cleid_occ R" passive="false" hold_stimulus="0.01" control_length="0.1685106454186493"/>
  <muscle name="cleid_occ L" passive="false" hold_stimulus="0.01" control_length="0.16850750772380402"/>
  <muscle name="digastric_ant R" passive="false" hold_stimulus="0.010000000016353643" control_length="0.013837214408322782"/>
  <muscle name="digastric_ant L" passive="false" hold_stimulus="0.010000000016353643" control_length="0.013837957731999416"/>
  <muscle name="digastric_post R" passive="false" hold_stimulus="0.010000000057401025" control_length="0.05350220301496459"/>
  <muscle name="digastric_post L" passive="false" hold_stimulus="0.010000000057401025" control_length="0.053502444480216599"/>
  <muscle name="iliocost_cerv_c5rib R" passive="false" hold_stimulus="0.036559567169213832" control_length="0.11033445690548216"/>
  <muscle name="iliocost_cerv_c5rib L" passive="false" hold_stimulus="0.036555939504005618" control_length="0.1103336560874929"/>
  <muscle name="levator_scap R" passive="false" hold_stimulus="0.053124649442875933" control_length="0.13812631954120802"/>
  <muscle name="levator_scap L" passive="false" hold_stimulus="0.053114967795900823" control_length="0.13812387248688343"/>
  <muscle name="long_cap_sklc4 R" passive="false" hold_stimulus="0.010000000145758987" control_length="0.075781030491222034"/>
  <muscle name="long_cap_sklc4 L" passive="false" hold_stimulus="0.010000000145758987" control_length="0.0757799068226164"/>
  <muscle name="long_col_c1c5 R" passive="false" hold_stimulus="0.010000000152585755" control_length="0.070306378773629899"/>
  <muscle name="long_col_c1c5 L" passive="false" hold_stimulus="0.010000000152585755" control_length="0.0703049521194275"/>
  <muscle name="long_col_c1thx R" passive="false" hold_stimulus="0.01" control_length="0.1689112877591403"/>
  <muscle name="long_col_c1thx L" passive="false" hold_stimulus="0.01" control_length="0.16891089737706505"/>
  <muscle name="long_col_c5thx R" passive="false" hold_stimulus="0.01" control_length="0.1080945860923696"/>
  <muscle name="long_col_c5thx L" passive="false" hold_stimulus="0.01" control_length="0.10809392622124406"/>
  <muscle name="longissi_cap_sklc6 R" passive="false" hold_stimulus="0.012541412860100463" control_length="0.098178445322574984"/>
  <muscle name="longissi_cap_sklc6 L" passive="false" hold_stimulus="0.012531961349583887" control_length="0.09817653875470321"/>
  <muscle name="longissi_cerv_c4thx R" passive="false" hold_stimulus="0.024721595461956188" control_length="0.17777192774002676"/>
  <muscle name="longissi_cerv_c4thx L" passive="false" hold_stimulus="0.024718519510899088" control_length="0.17777085602201215"/>
  <muscle name="obl_cap_inf R" passive="false" hold_stimulus="0.01" control_length="0.052677173775848726"/>
  <muscle name="obl_cap_inf L" passive="false" hold_stimulus="0.01" control_length="0.052676626188274171"/>
  <muscle name="obl_cap_sup R" passive="false" hold_stimulus="0.010000000039755324" control_length="0.043998384641187806"/>
  <muscle name="obl_cap_sup L" passive="false" hold_stimulus="0.010000000039755324" control_length="0.043998610177186155"/>
  <muscle name="rectcap_post_maj R" passive="false" hold_stimulus="0.010000003038501274" control_length="0.054681720730405413"/>
  <muscle name="rectcap_post_maj L" passive="false" hold_stimulus="0.010000003038501624" control_length="0.054681640996924019"/>
  <muscle name="rectcap_post_min R" passive="false" hold_stimulus="0.010000000174590457" control_length="0.03394876533581806"/>
  <muscle name="rectcap_post_min L" passive="false" hold_stimulus="0.010000000174590457" control_length="0.033948852769962401"/>
  <muscle name="scalenus_ant R" passive="false" hold_stimulus="0.01" control_length="0.095274123294761592"/>
  <muscle name="scalenus_ant L" passive="false" hold_stimulus="0.01" control_length="0.095272862553223855"/>
  <muscle name="scalenus_med R" passive="false" hold_stimulus="0.01" control_length="0.10851326129764212"/>
  <muscle name="scalenus_med L" passive="false" hold_stimulus="0.01" control_length="0.10851146851937958"/>
  <muscle name="scalenus_post R" passive="false" hold_stimulus="0.01" control_length="0.12968496648635275"/>
  <muscle name="scalenus_post L" passive="false" hold_stimulus="0.01" control_length="0.12968399475753722"/>
  <muscle name="semi_cap_sklc5 R" passive="false" hold_stimulus="0.010000001786013391" control_length="0.10619274839393258"/>
  <muscle name="semi_cap_sklc5 L" passive="false" hold_stimulus="0.010000001786013291" control_length="0.10619219644684126"/>
  <muscle name="semi_cap_sklthx R" passive="false" hold_stimulus="0.053543059480577575" control_length="0.14598951238993163"/>
  <muscle name="semi_cap_sklthx L" passive="false" hold_stimulus="0.053537079497745187" control_length="0.14598787658933643"/>
  <muscle name="semi_cerv_c3thx R" passive="false" hold_stimulus="0.067348983444773455" control_length="0.097992132932007828"/>
  <muscle name="semi_cerv_c3thx L" passive="false" hold_stimulus="0.067346455647429415" control_length="0.097991684721318986"/>
  <muscle name="splen_cap_sklc6 R" passive="false" hold_stimulus="0.040386809803980996" control_length="0.12104256334182779"/>
  <muscle name="splen_cap_sklc6 L" passive="false" hold_stimulus="0.040381790381500395" control_length="0.12104138339808442"/>
  <muscle name="splen_cap_sklthx R" passive="false" hold_stimulus="0.043381724316402394" control_length="0.18240552700536133"/>
  <muscle name="splen_cap_sklthx L" passive="false" hold_stimulus="0.043374932951922206" control_length="0.18240315020316697"/>
  <muscle name="splen_cerv_c3thx R" passive="false" hold_stimulus="0.018038530225207874" control_length="0.20869671709488188"/>
  <muscle name="splen_cerv_c3thx L" passive="false" hold_stimulus="0.018036007577772208" control_length="0.20869570222547762"/>
  <muscle name="stern_mast R" passive="false" hold_stimulus="0.01" control_length="0.16477682119777257"/>
  <muscle name="stern_mast L" passive="false" hold_stimulus="0.01" control_length="0.1647753619290335"/>
  <muscle name="trap_acr R" passive="false" hold_stimulus="0.01" control_length="0.1733464046939856"/>
  <muscle name="trap_acr L" passive="false" hold_stimulus="0.01" control_length="0.17334641202131651"/>
  <muscle name="trap_cl R" passive="false" hold_stimulus="0.010000000011590201" control_length="0.19803191215150731"/>
  <muscle name="trap_cl L" passive="false" hold_stimulus="0.010000000011590201" control_length="0.19802844590891469"/>
</hsm_state>
