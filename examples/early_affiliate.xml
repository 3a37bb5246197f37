<?xml version="1.0" encoding="UTF-8"?>
<!-- An affiliate early in its phrase after a far-away stroke: the second phrase begins with its affiliate
     "up there", whose stroke is high above the right shoulder. The preparation from the first gesture's
     place takes longer than the normal pause allows, so the scheduler lets the preparation precede speech
     and stretches the silent pause between the phrases exactly as much as it needs. -->
<definition>
  <utterance>
    <specification>
      The key lies <time id="t1"/> down here, <time id="t2" chunkborder="true"/>
      <time id="t3"/> up there <time id="t4"/> it was never found.
    </specification>
    <behaviorspec id="down">
      <gesture>
        <affiliate onset="t1" end="t2" focus="down"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirL"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirAD"/>
            <static scope="right_arm" slot="HandLocation" value="LocHip LocCenterRight LocNorm"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
    <behaviorspec id="up">
      <gesture>
        <affiliate onset="t3" end="t4" focus="up"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirA"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirU"/>
            <static scope="right_arm" slot="HandLocation" value="LocAboveHead LocPeripheryRight LocNorm"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
