<?xml version="1.0" encoding="UTF-8"?>
<!--
  coverbal's BML gestuary: the lexemes of <gesture lexeme>, <head lexeme> and <faceLexeme lexeme> as MURML
  gesture templates (a gesture lexicon, read by the MURML reader). Each <gesture>'s id is the lexeme, its
  scope the BML behaviour it serves: hand (<gesture>), head (<head>), face (<faceLexeme>, <faceShift>);
  <function> names what it signals. bml::Gestuary (src/bml/gestuary.h) instantiates them:
  - hand templates are written for the right arm, one-handed, or as a SymMS symmetry (two-handed by
    default); mode LEFT_HAND mirrors the right arm's template to the left arm, BOTH_HANDS makes it a SymMS
    symmetry, RIGHT_HAND takes the right arm's part of a two-handed template;
  - head templates are one stroke as a dynamic Neck movement of numeric gaze directions (the head turns
    the NECK influence's head_share of the way, data/motor/mcp.json); repetition repeats the stroke, amount scales each
    direction's angle from straight ahead (amount 1 as written here: 20 degrees for a nod, 25 for a shake);
  - face templates are keyframes of face controls (data/murml/vocabulary.json), amount scaling their values.
  The timing is not written here: BML's sync points time the instance.
-->
<gestures>

  <!-- Gestures (scope hand): the right arm's form. -->

  <gesture id="BEAT" scope="hand">
    <function name="signal_emphasis"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSneutral"/>
        <static slot="ExtFingerOrientation" value="DirA"/>
        <static slot="PalmOrientation" value="PalmLU"/>
        <dynamic slot="HandLocation">
          <dynamicElement type="linear">
            <value type="start" name="LocLowerChest LocCenterRight LocNorm"/>
            <value type="end" name="LocStomach LocCenterRight LocNorm"/>
          </dynamicElement>
        </dynamic>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="POINT" scope="hand">
    <function name="refer_to_loc"/>
    <constraints stroke="point">
      <parallel>
        <static slot="HandShape" value="BSifinger"/>
        <static slot="ExtFingerOrientation" value="DirA"/>
        <static slot="PalmOrientation" value="PalmL"/>
        <static slot="HandLocation" value="LocShoulder LocCenterRight LocFar"/>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="CONTRAST" scope="hand">
    <function name="signal_contrast"/>
    <constraints>
      <symmetrical dominant="right_arm" symmetry="SymMS">
        <parallel>
          <static slot="HandShape" value="BSflat"/>
          <static slot="ExtFingerOrientation" value="DirA"/>
          <static slot="PalmOrientation" value="PalmL"/>
          <dynamic slot="HandLocation">
            <dynamicElement type="linear">
              <value type="start" name="LocChest LocCenterRight LocNorm"/>
              <value type="end" name="LocLowerChest LocPeripheryRight LocNorm"/>
            </dynamicElement>
          </dynamic>
        </parallel>
      </symmetrical>
    </constraints>
  </gesture>

  <gesture id="OFFER" scope="hand">
    <function name="signal_offer-information"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSdflato"/>
        <static slot="ExtFingerOrientation" value="DirA"/>
        <static slot="PalmOrientation" value="PalmU"/>
        <dynamic slot="HandLocation">
          <dynamicElement type="linear">
            <value type="start" name="LocStomach LocCenterRight LocNear"/>
            <value type="end" name="LocLowerChest LocCenterRight LocFar"/>
          </dynamicElement>
        </dynamic>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="STOP" scope="hand">
    <function name="signal_rejection"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSflat"/>
        <static slot="ExtFingerOrientation" value="DirU"/>
        <static slot="PalmOrientation" value="PalmA"/>
        <dynamic slot="HandLocation">
          <dynamicElement type="linear">
            <value type="start" name="LocUpperChest LocCenterRight LocNorm"/>
            <value type="end" name="LocUpperChest LocCenterRight LocFFar"/>
          </dynamicElement>
        </dynamic>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="CUP" scope="hand">
    <function name="signal_provide.presentate"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="ASLclarge"/>
        <static slot="ExtFingerOrientation" value="DirA"/>
        <static slot="PalmOrientation" value="PalmU"/>
        <static slot="HandLocation" value="LocLowerChest LocCenterRight LocNorm"/>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="WAVE" scope="hand">
    <function name="signal_greeting"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSffinger"/>
        <static slot="ExtFingerOrientation" value="DirU"/>
        <static slot="PalmOrientation" value="PalmA"/>
        <dynamic slot="HandLocation">
          <dynamicElement type="linear">
            <value type="start" name="LocEyes LocCenterRRight LocNorm"/>
            <value type="end" name="LocEyes LocPeripheryRight LocNorm"/>
          </dynamicElement>
          <dynamicElement type="linear">
            <value type="end" name="LocEyes LocCenterRRight LocNorm"/>
          </dynamicElement>
          <dynamicElement type="linear">
            <value type="end" name="LocEyes LocPeripheryRight LocNorm"/>
          </dynamicElement>
          <dynamicElement type="linear">
            <value type="end" name="LocEyes LocCenterRRight LocNorm"/>
          </dynamicElement>
        </dynamic>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="ENUMERATE" scope="hand">
    <function name="signal_enumeration"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSifinger"/>
        <static slot="ExtFingerOrientation" value="DirU"/>
        <static slot="PalmOrientation" value="PalmT"/>
        <dynamic slot="HandLocation">
          <dynamicElement type="linear">
            <value type="start" name="LocShoulder LocCenterRight LocNorm"/>
            <value type="end" name="LocUpperChest LocCenterRight LocNorm"/>
          </dynamicElement>
        </dynamic>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="RAISE_FOREFINGER" scope="hand">
    <function name="signal_admonition"/>
    <constraints>
      <parallel>
        <static slot="HandShape" value="BSifinger"/>
        <static slot="ExtFingerOrientation" value="DirU"/>
        <static slot="PalmOrientation" value="PalmA"/>
        <static slot="HandLocation" value="LocShoulder LocCenterRight LocNorm"/>
      </parallel>
    </constraints>
  </gesture>

  <gesture id="SHRUG" scope="hand">
    <function name="signal_unconcerned"/>
    <constraints>
      <symmetrical dominant="right_arm" symmetry="SymMS">
        <parallel>
          <static slot="HandShape" value="BSdflato"/>
          <static slot="ExtFingerOrientation" value="DirAR"/>
          <static slot="PalmOrientation" value="PalmU"/>
          <dynamic slot="HandLocation">
            <dynamicElement type="linear">
              <value type="start" name="LocStomach LocCenterRight LocNorm"/>
              <value type="end" name="LocLowerChest LocPeripheryRight LocNorm"/>
            </dynamicElement>
          </dynamic>
        </parallel>
      </symmetrical>
    </constraints>
  </gesture>

  <gesture id="SIZE" scope="hand">
    <function name="signal_size-large"/>
    <constraints>
      <symmetrical dominant="right_arm" symmetry="SymMS">
        <parallel>
          <static slot="HandShape" value="BSflat"/>
          <static slot="ExtFingerOrientation" value="DirA"/>
          <static slot="PalmOrientation" value="PalmL"/>
          <dynamic slot="HandLocation">
            <dynamicElement type="linear">
              <value type="start" name="LocChest LocCCenterRight LocNorm"/>
              <value type="end" name="LocChest LocCenterRRight LocNorm"/>
            </dynamicElement>
          </dynamic>
        </parallel>
      </symmetrical>
    </constraints>
  </gesture>

  <!-- Head movements (scope head): one stroke of gaze directions, x y z in the body frame. -->

  <gesture id="NOD" scope="head">
    <function name="signal_agree"/>
    <constraints>
      <dynamic slot="Neck" scope="neck">
        <dynamicElement type="linear">
          <value type="start" name="0 0 1"/>
          <value type="end" name="0 -0.364 1"/>
        </dynamicElement>
        <dynamicElement type="linear">
          <value type="end" name="0 0 1"/>
        </dynamicElement>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="SHAKE" scope="head">
    <function name="signal_disagree"/>
    <constraints>
      <dynamic slot="Neck" scope="neck">
        <dynamicElement type="linear">
          <value type="start" name="0 0 1"/>
          <value type="end" name="-0.466 0 1"/>
        </dynamicElement>
        <dynamicElement type="linear">
          <value type="end" name="0.466 0 1"/>
        </dynamicElement>
        <dynamicElement type="linear">
          <value type="end" name="0 0 1"/>
        </dynamicElement>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="TOSS" scope="head">
    <function name="signal_attending"/>
    <constraints>
      <dynamic slot="Neck" scope="neck">
        <dynamicElement type="linear">
          <value type="start" name="0 0 1"/>
          <value type="end" name="0 0.364 1"/>
        </dynamicElement>
        <dynamicElement type="linear">
          <value type="end" name="0 0 1"/>
        </dynamicElement>
      </dynamic>
    </constraints>
  </gesture>

  <!-- Facial expressions (scope face): keyframes of face controls, at their full amount. -->

  <gesture id="RAISE_BROWS" scope="face">
    <function name="signal_surprise"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_BRAUE_LINKS 0) (MUSCLE_BRAUE_RECHTS 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_BRAUE_LINKS 1) (MUSCLE_BRAUE_RECHTS 1)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_BRAUE_LINKS 1) (MUSCLE_BRAUE_RECHTS 1)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_BRAUE_LINKS 0) (MUSCLE_BRAUE_RECHTS 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="RAISE_LEFT_BROW" scope="face">
    <function name="signal_doubt"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_BRAUE_LINKS 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_BRAUE_LINKS 1)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_BRAUE_LINKS 1)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_BRAUE_LINKS 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="RAISE_RIGHT_BROW" scope="face">
    <function name="signal_doubt"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_BRAUE_RECHTS 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_BRAUE_RECHTS 1)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_BRAUE_RECHTS 1)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_BRAUE_RECHTS 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="LOWER_BROWS" scope="face">
    <function name="signal_concentration"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_BRAUE_LINKS 0) (MUSCLE_BRAUE_RECHTS 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_BRAUE_LINKS -0.8) (MUSCLE_BRAUE_RECHTS -0.8)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_BRAUE_LINKS -0.8) (MUSCLE_BRAUE_RECHTS -0.8)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_BRAUE_LINKS 0) (MUSCLE_BRAUE_RECHTS 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="FROWN" scope="face">
    <function name="signal_disapproval"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_BRAUE_RUNZELN 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_BRAUE_RUNZELN 1)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_BRAUE_RUNZELN 1)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_BRAUE_RUNZELN 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="SMILE" scope="face">
    <function name="signal_friendliness"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_MUND_LINKS_GRINSEN 0) (MUSCLE_MUND_RECHTS_GRINSEN 0)</posture></frame>
            <frame ftime="0.4"><posture>(MUSCLE_MUND_LINKS_GRINSEN 1) (MUSCLE_MUND_RECHTS_GRINSEN 1)</posture></frame>
            <frame ftime="1.2"><posture>(MUSCLE_MUND_LINKS_GRINSEN 1) (MUSCLE_MUND_RECHTS_GRINSEN 1)</posture></frame>
            <frame ftime="1.6"><posture>(MUSCLE_MUND_LINKS_GRINSEN 0) (MUSCLE_MUND_RECHTS_GRINSEN 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="ANGRY" scope="face">
    <function name="signal_anger"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_MUND_LINKS_BOESE 0) (MUSCLE_MUND_RECHTS_BOESE 0) (MUSCLE_BRAUE_RUNZELN 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_MUND_LINKS_BOESE 1) (MUSCLE_MUND_RECHTS_BOESE 1) (MUSCLE_BRAUE_RUNZELN 0.8)</posture></frame>
            <frame ftime="1.0"><posture>(MUSCLE_MUND_LINKS_BOESE 1) (MUSCLE_MUND_RECHTS_BOESE 1) (MUSCLE_BRAUE_RUNZELN 0.8)</posture></frame>
            <frame ftime="1.4"><posture>(MUSCLE_MUND_LINKS_BOESE 0) (MUSCLE_MUND_RECHTS_BOESE 0) (MUSCLE_BRAUE_RUNZELN 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="CLOSE_EYES" scope="face">
    <function name="signal_thinking"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_AUGE_LINKS_LID 0) (MUSCLE_AUGE_RECHTS_LID 0)</posture></frame>
            <frame ftime="0.15"><posture>(MUSCLE_AUGE_LINKS_LID 1) (MUSCLE_AUGE_RECHTS_LID 1)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_AUGE_LINKS_LID 1) (MUSCLE_AUGE_RECHTS_LID 1)</posture></frame>
            <frame ftime="1.0"><posture>(MUSCLE_AUGE_LINKS_LID 0) (MUSCLE_AUGE_RECHTS_LID 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

  <gesture id="OPEN_MOUTH" scope="face">
    <function name="signal_surprise"/>
    <constraints>
      <dynamic>
        <keyframing mode="spline" scope="face">
          <phase>
            <frame ftime="0"><posture>(MUSCLE_KIEFER_AUF 0)</posture></frame>
            <frame ftime="0.3"><posture>(MUSCLE_KIEFER_AUF 0.6)</posture></frame>
            <frame ftime="0.8"><posture>(MUSCLE_KIEFER_AUF 0.6)</posture></frame>
            <frame ftime="1.1"><posture>(MUSCLE_KIEFER_AUF 0)</posture></frame>
          </phase>
        </keyframing>
      </dynamic>
    </constraints>
  </gesture>

</gestures>
