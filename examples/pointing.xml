<?xml version="1.0" encoding="UTF-8"?>
<!-- A pointing gesture without focus, the gaze following it: the index finger of the left hand points to the
     agent's left, at shoulder height, while the head turns that way; the stroke starts 0.3 s before the
     affiliate "over there". -->
<definition>
  <utterance>
    <specification>
      The exit is <time id="t1"/> over there <time id="t2"/> on the left.
    </specification>
    <behaviorspec id="point">
      <gesture>
        <affiliate onset="t1" end="t2"/>
        <constraints>
          <parallel>
            <static scope="left_arm" slot="HandShape" value="BSifinger"/>
            <static scope="left_arm" slot="PalmOrientation" value="DirD"/>
            <static scope="left_arm" slot="ExtFingerOrientation" value="DirAL"/>
            <static scope="left_arm" slot="HandLocation" value="LocShoulder LocPeripheryLeft LocFar"/>
            <static scope="head" slot="GazeDirection" value="DirAL"/>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
