<?xml version="1.0" encoding="UTF-8"?>
<!-- Three German intonation phrases with three two-handed gestures, after the utterance of Kopp & Wachsmuth
     2004, Figures 9 and 10 (a subject describing a geometric shape): the first two gestures static, the last
     one dynamic; narrow focus in the first two phrases. Render with: coverbal render shape_de.xml -o OUT
     (the voice is taken from the file's language unless --voice is given: use --voice de). -->
<definition>
  <utterance>
    <specification>
      Das ist ein <time id="a1"/> Rechteck, <time id="a2" chunkborder="true"/>
      es ist <time id="b1"/> so breit <time id="b2" chunkborder="true"/>
      und geht dann <time id="c1"/> schräg nach oben. <time id="c2"/>
    </specification>
    <behaviorspec id="frame">
      <gesture>
        <affiliate onset="a1" end="a2" focus="Rechteck"/>
        <constraints>
          <symmetrical dominant="right_arm" symmetry="SymMS">
            <parallel>
              <static slot="HandShape" value="BSflat"/>
              <static slot="PalmOrientation" value="DirA"/>
              <static slot="ExtFingerOrientation" value="DirU"/>
              <static slot="HandLocation" value="LocUpperChest LocCenterRight LocNorm"/>
            </parallel>
          </symmetrical>
        </constraints>
      </gesture>
    </behaviorspec>
    <behaviorspec id="width">
      <gesture>
        <affiliate onset="b1" end="b2" focus="breit"/>
        <constraints>
          <symmetrical dominant="right_arm" symmetry="SymMS">
            <parallel>
              <static slot="HandShape" value="BSflat"/>
              <static slot="PalmOrientation" value="DirL"/>
              <static slot="ExtFingerOrientation" value="DirA"/>
              <static slot="HandLocation" value="LocChest LocPeripheryRight LocNorm"/>
            </parallel>
          </symmetrical>
        </constraints>
      </gesture>
    </behaviorspec>
    <behaviorspec id="slope">
      <gesture>
        <affiliate onset="c1" end="c2"/>
        <constraints>
          <symmetrical dominant="right_arm" symmetry="SymMS">
            <parallel>
              <static slot="HandShape" value="BSifinger"/>
              <static slot="PalmOrientation" value="DirD"/>
              <static slot="ExtFingerOrientation" value="DirA"/>
              <dynamic slot="HandLocation">
                <dynamicElement type="linear">
                  <value type="start" name="LocStomach LocCenterRight LocNorm"/>
                  <value type="end" name="LocShoulder LocPeripheryRight LocNorm"/>
                </dynamicElement>
              </dynamic>
            </parallel>
          </symmetrical>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
