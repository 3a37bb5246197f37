<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-handed symmetric dynamic gesture: both flat hands, palms facing each other, move apart
     (the left hand mirrors the right, SymMS), then a hold over the rest of the affiliate. No focus. -->
<definition>
  <utterance>
    <specification>
      The table was <time id="t1"/> about this long. <time id="t2"/>
    </specification>
    <behaviorspec id="apart">
      <gesture>
        <affiliate onset="t1" end="t2"/>
        <constraints>
          <symmetrical dominant="right_arm" symmetry="SymMS">
            <parallel>
              <static slot="HandShape" value="BSflat"/>
              <static slot="PalmOrientation" value="DirL"/>
              <static slot="ExtFingerOrientation" value="DirA"/>
              <dynamic slot="HandLocation">
                <dynamicElement type="linear">
                  <value type="start" name="LocLowerChest LocCCenterRight LocNorm"/>
                  <value type="end" name="LocLowerChest LocPeripheryRight LocNorm"/>
                </dynamicElement>
              </dynamic>
            </parallel>
          </symmetrical>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
