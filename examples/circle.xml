<?xml version="1.0" encoding="UTF-8"?>
<!-- A circular dynamic gesture after Kopp & Wachsmuth 2004, Figure 7: an expressive phase of three
     curvilinear guiding strokes that together form a circle in front of the right chest (numbers are
     centimetres from the midpoint between the shoulders: x to the agent's left, y up, z forward). No focus:
     the stroke starts 0.3 s before the affiliate "round". -->
<definition>
  <utterance>
    <specification>
      The wheel is <time id="t1"/> round like this. <time id="t2"/>
    </specification>
    <behaviorspec id="circle">
      <gesture>
        <affiliate onset="t1" end="t2"/>
        <constraints>
          <parallel>
            <static scope="right_arm" slot="HandShape" value="BSifinger"/>
            <static scope="right_arm" slot="PalmOrientation" value="DirD"/>
            <static scope="right_arm" slot="ExtFingerOrientation" value="DirA"/>
            <dynamic scope="right_arm" slot="HandLocation">
              <dynamicElement type="curve">
                <value type="start" name="-15 -8 35"/>
                <value type="end" name="-25.39 -26 35"/>
                <value type="normal" name="DirA"/>
                <value type="shape" name="RightC"/>
                <value type="extent" name="0.58"/>
              </dynamicElement>
              <dynamicElement type="curve">
                <value type="start" name="-25.39 -26 35"/>
                <value type="end" name="-4.61 -26 35"/>
                <value type="normal" name="DirA"/>
                <value type="shape" name="RightC"/>
                <value type="extent" name="0.58"/>
              </dynamicElement>
              <dynamicElement type="curve">
                <value type="start" name="-4.61 -26 35"/>
                <value type="end" name="-15 -8 35"/>
                <value type="normal" name="DirA"/>
                <value type="shape" name="RightC"/>
                <value type="extent" name="0.58"/>
              </dynamicElement>
            </dynamic>
          </parallel>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
