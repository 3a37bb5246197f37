<?xml version="1.0" encoding="UTF-8"?>
<!-- Quick successive gestures. In the first phrase two pointing gestures follow each other closely: when
     the first one's hold is over, the second one's preparation is due within the direct threshold, so the
     hand does not retract but moves straight on into it (co-articulation, transition "direct"). The third
     gesture, in the next phrase, takes over the second one's retraction in mid-movement, blending into it. -->
<definition>
  <utterance>
    <specification>
      First <time id="t1"/> this one <time id="t2"/> and a bit later <time id="t3"/> that one, <time id="t4" chunkborder="true"/>
      then <time id="t5"/> the last one. <time id="t6"/>
    </specification>
    <behaviorspec id="this">
      <gesture>
        <affiliate onset="t1" end="t2" focus="this"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirD"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirA"/>
            <static scope="right_arm" slot="HandLocation" value="LocChest LocCenterRight LocFar"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
    <behaviorspec id="that">
      <gesture>
        <affiliate onset="t3" end="t4"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirD"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirAR"/>
            <static scope="right_arm" slot="HandLocation" value="LocChest LocPeripheryRight LocFar"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
    <behaviorspec id="last">
      <gesture>
        <affiliate onset="t5" end="t6" focus="last"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirD"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirA"/>
            <static scope="right_arm" slot="HandLocation" value="LocUpperChest LocCenterRight LocFar"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
