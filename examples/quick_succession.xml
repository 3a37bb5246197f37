<?xml version="1.0" encoding="UTF-8"?>
<!-- Quick successive gestures: two short phrases whose strokes lie close in space and time. The first
     gesture's hold is over just before the second gesture's preparation is due, so the hand does not retract
     but moves straight on into the next preparation (co-articulation, transition "direct"). -->
<definition>
  <utterance>
    <specification>
      First <time id="t1"/> this one, <time id="t2" chunkborder="true"/> then <time id="t3"/> that one. <time id="t4"/>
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
        <affiliate onset="t3" end="t4" focus="that"/>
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
  </utterance>
</definition>
