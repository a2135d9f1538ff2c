<additional>
  <!-- Link order as netconvert numbered it: 0-3 from NC, 4-7 from EC, 8-11 from SC, 12-15 from WC.
       East-west green first so the ego (from the south) arrives on red and waits. -->
  <tlLogic id="C" type="static" programID="scenario" offset="0">
    <phase duration="24" state="rrrrGGGgrrrrGGGg"/>
    <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    <phase duration="25" state="GGGgrrrrGGGgrrrr"/>
    <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
  </tlLogic>
</additional>
