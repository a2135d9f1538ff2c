<additional>
  <poly id="north_0" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-330.00,9.50 -321.78,9.50 -321.78,20.17 -330.00,20.17">
    <param key="height" value="11.3"/>
  </poly>
  <poly id="north_1" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-317.33,9.50 -305.16,9.50 -305.16,24.05 -317.33,24.05">
    <param key="height" value="8.6"/>
  </poly>
  <poly id="north_2" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-305.07,12.50 -287.43,12.50 -287.43,25.19 -305.07,25.19">
    <param key="height" value="11.5"/>
  </poly>
  <poly id="north_3" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-283.35,10.50 -258.44,10.50 -258.44,22.92 -283.35,22.92">
    <param key="height" value="9.2"/>
  </poly>
  <poly id="north_4" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-258.08,12.50 -245.64,12.50 -245.64,26.84 -258.08,26.84">
    <param key="height" value="11.6"/>
  </poly>
  <poly id="north_5" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-241.43,11.50 -230.19,11.50 -230.19,22.31 -241.43,22.31">
    <param key="height" value="8.6"/>
  </poly>
  <poly id="north_6" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-223.25,11.50 -199.62,11.50 -199.62,25.41 -223.25,25.41">
    <param key="height" value="9.4"/>
  </poly>
  <poly id="north_7" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-199.51,10.50 -179.97,10.50 -179.97,21.82 -199.51,21.82">
    <param key="height" value="7.5"/>
  </poly>
  <poly id="north_8" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-179.63,9.50 -162.96,9.50 -162.96,23.40 -179.63,23.40">
    <param key="height" value="10.5"/>
  </poly>
  <poly id="north_9" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-162.36,12.50 -140.14,12.50 -140.14,24.34 -162.36,24.34">
    <param key="height" value="8.9"/>
  </poly>
  <poly id="north_10" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-139.64,12.50 -126.33,12.50 -126.33,23.54 -139.64,23.54">
    <param key="height" value="7.3"/>
  </poly>
  <poly id="north_11" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-125.75,9.50 -105.70,9.50 -105.70,21.21 -125.75,21.21">
    <param key="height" value="10.4"/>
  </poly>
  <poly id="north_12" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-100.89,9.50 -86.88,9.50 -86.88,21.92 -100.89,21.92">
    <param key="height" value="7.5"/>
  </poly>
  <poly id="north_13" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-86.36,9.50 -66.89,9.50 -66.89,25.26 -86.36,25.26">
    <param key="height" value="9.2"/>
  </poly>
  <poly id="north_14" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-66.38,10.50 -49.81,10.50 -49.81,23.49 -66.38,23.49">
    <param key="height" value="15.7"/>
  </poly>
  <poly id="north_15" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-49.22,11.50 -32.40,11.50 -32.40,25.04 -49.22,25.04">
    <param key="height" value="16.4"/>
  </poly>
  <poly id="north_16" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-25.50,10.50 -5.03,10.50 -5.03,26.34 -25.50,26.34">
    <param key="height" value="15.4"/>
  </poly>
  <poly id="north_17" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-4.56,12.50 11.90,12.50 11.90,23.92 -4.56,23.92">
    <param key="height" value="8.1"/>
  </poly>
  <poly id="north_18" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="12.01,9.50 20.82,9.50 20.82,20.25 12.01,20.25">
    <param key="height" value="16.5"/>
  </poly>
  <poly id="north_19" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="21.35,9.50 43.55,9.50 43.55,25.18 21.35,25.18">
    <param key="height" value="16.5"/>
  </poly>
  <poly id="north_20" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="43.89,9.50 61.13,9.50 61.13,23.76 43.89,23.76">
    <param key="height" value="12.5"/>
  </poly>
  <poly id="north_21" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="61.56,9.50 77.86,9.50 77.86,23.80 61.56,23.80">
    <param key="height" value="12.1"/>
  </poly>
  <poly id="north_22" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="78.18,11.50 92.42,11.50 92.42,22.65 78.18,22.65">
    <param key="height" value="10.2"/>
  </poly>
  <poly id="north_23" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="92.52,9.50 115.88,9.50 115.88,20.21 92.52,20.21">
    <param key="height" value="11.7"/>
  </poly>
  <poly id="north_24" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="123.41,12.50 135.09,12.50 135.09,27.84 123.41,27.84">
    <param key="height" value="10.4"/>
  </poly>
  <poly id="north_25" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="142.21,12.50 163.44,12.50 163.44,27.46 142.21,27.46">
    <param key="height" value="7.4"/>
  </poly>
  <poly id="north_26" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="163.61,9.50 181.26,9.50 181.26,22.11 163.61,22.11">
    <param key="height" value="14.7"/>
  </poly>
  <poly id="north_27" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="181.75,10.50 196.67,10.50 196.67,21.69 181.75,21.69">
    <param key="height" value="9.4"/>
  </poly>
  <poly id="north_28" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="197.24,12.50 207.26,12.50 207.26,23.80 197.24,23.80">
    <param key="height" value="17.7"/>
  </poly>
  <poly id="north_29" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="207.80,11.50 223.93,11.50 223.93,25.41 207.80,25.41">
    <param key="height" value="14.2"/>
  </poly>
  <poly id="north_30" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="229.86,9.50 243.21,9.50 243.21,22.34 229.86,22.34">
    <param key="height" value="7.1"/>
  </poly>
  <poly id="north_31" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="243.37,10.50 256.49,10.50 256.49,25.84 243.37,25.84">
    <param key="height" value="9.7"/>
  </poly>
  <poly id="north_32" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="256.96,12.50 269.15,12.50 269.15,26.13 256.96,26.13">
    <param key="height" value="16.3"/>
  </poly>
  <poly id="north_33" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="269.66,12.50 289.73,12.50 289.73,26.75 269.66,26.75">
    <param key="height" value="7.2"/>
  </poly>
  <poly id="north_34" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="289.91,11.50 306.36,11.50 306.36,27.14 289.91,27.14">
    <param key="height" value="9.9"/>
  </poly>
  <poly id="north_35" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="306.48,12.50 330.44,12.50 330.44,27.10 306.48,27.10">
    <param key="height" value="7.5"/>
  </poly>
  <poly id="south_0" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-330.00,-10.50 -321.13,-10.50 -321.13,-26.23 -330.00,-26.23">
    <param key="height" value="14.5"/>
  </poly>
  <poly id="south_1" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-321.07,-11.50 -303.18,-11.50 -303.18,-23.47 -321.07,-23.47">
    <param key="height" value="15.0"/>
  </poly>
  <poly id="south_2" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-298.99,-12.50 -285.36,-12.50 -285.36,-22.77 -298.99,-22.77">
    <param key="height" value="11.5"/>
  </poly>
  <poly id="south_3" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-285.03,-10.50 -275.66,-10.50 -275.66,-23.46 -285.03,-23.46">
    <param key="height" value="12.2"/>
  </poly>
  <poly id="south_4" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-275.37,-10.50 -255.03,-10.50 -255.03,-25.90 -275.37,-25.90">
    <param key="height" value="16.1"/>
  </poly>
  <poly id="south_5" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-247.05,-11.50 -230.68,-11.50 -230.68,-23.65 -247.05,-23.65">
    <param key="height" value="17.3"/>
  </poly>
  <poly id="south_6" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-230.49,-11.50 -215.48,-11.50 -215.48,-24.01 -230.49,-24.01">
    <param key="height" value="17.4"/>
  </poly>
  <poly id="south_7" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-208.56,-12.50 -192.44,-12.50 -192.44,-24.91 -208.56,-24.91">
    <param key="height" value="16.0"/>
  </poly>
  <poly id="south_8" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-192.19,-9.50 -174.18,-9.50 -174.18,-24.21 -192.19,-24.21">
    <param key="height" value="12.0"/>
  </poly>
  <poly id="south_9" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-173.99,-11.50 -153.23,-11.50 -153.23,-22.68 -173.99,-22.68">
    <param key="height" value="14.1"/>
  </poly>
  <poly id="south_10" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-147.86,-10.50 -122.59,-10.50 -122.59,-23.03 -147.86,-23.03">
    <param key="height" value="10.4"/>
  </poly>
  <poly id="south_11" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-122.10,-10.50 -106.54,-10.50 -106.54,-20.91 -122.10,-20.91">
    <param key="height" value="14.2"/>
  </poly>
  <poly id="south_12" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-105.96,-10.50 -95.86,-10.50 -95.86,-25.61 -105.96,-25.61">
    <param key="height" value="14.8"/>
  </poly>
  <poly id="south_13" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-95.39,-12.50 -79.62,-12.50 -79.62,-22.97 -95.39,-22.97">
    <param key="height" value="8.0"/>
  </poly>
  <poly id="south_14" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-79.33,-10.50 -68.75,-10.50 -68.75,-23.12 -79.33,-23.12">
    <param key="height" value="8.7"/>
  </poly>
  <poly id="south_15" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-68.56,-9.50 -45.32,-9.50 -45.32,-22.79 -68.56,-22.79">
    <param key="height" value="15.5"/>
  </poly>
  <poly id="south_16" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-44.82,-12.50 -22.10,-12.50 -22.10,-26.69 -44.82,-26.69">
    <param key="height" value="9.5"/>
  </poly>
  <poly id="south_17" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-21.64,-12.50 -8.90,-12.50 -8.90,-25.77 -21.64,-25.77">
    <param key="height" value="15.7"/>
  </poly>
  <poly id="south_18" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="-8.71,-12.50 10.20,-12.50 10.20,-26.55 -8.71,-26.55">
    <param key="height" value="15.2"/>
  </poly>
  <poly id="south_19" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="16.95,-9.50 27.53,-9.50 27.53,-25.26 16.95,-25.26">
    <param key="height" value="14.9"/>
  </poly>
  <poly id="south_20" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="28.11,-12.50 39.21,-12.50 39.21,-25.57 28.11,-25.57">
    <param key="height" value="14.5"/>
  </poly>
  <poly id="south_21" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="39.44,-11.50 63.60,-11.50 63.60,-26.44 39.44,-26.44">
    <param key="height" value="10.7"/>
  </poly>
  <poly id="south_22" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="64.05,-9.50 85.02,-9.50 85.02,-22.40 64.05,-22.40">
    <param key="height" value="10.4"/>
  </poly>
  <poly id="south_23" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="85.47,-9.50 104.12,-9.50 104.12,-21.57 85.47,-21.57">
    <param key="height" value="16.4"/>
  </poly>
  <poly id="south_24" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="104.66,-9.50 123.46,-9.50 123.46,-24.38 104.66,-24.38">
    <param key="height" value="7.7"/>
  </poly>
  <poly id="south_25" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="123.97,-11.50 138.23,-11.50 138.23,-22.58 123.97,-22.58">
    <param key="height" value="7.8"/>
  </poly>
  <poly id="south_26" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="138.54,-9.50 163.87,-9.50 163.87,-21.90 138.54,-21.90">
    <param key="height" value="8.1"/>
  </poly>
  <poly id="south_27" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="164.18,-9.50 175.09,-9.50 175.09,-19.72 164.18,-19.72">
    <param key="height" value="7.8"/>
  </poly>
  <poly id="south_28" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="175.26,-9.50 197.08,-9.50 197.08,-23.89 175.26,-23.89">
    <param key="height" value="8.1"/>
  </poly>
  <poly id="south_29" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="204.56,-11.50 223.47,-11.50 223.47,-27.04 204.56,-27.04">
    <param key="height" value="10.9"/>
  </poly>
  <poly id="south_30" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="224.07,-12.50 243.73,-12.50 243.73,-28.36 224.07,-28.36">
    <param key="height" value="14.8"/>
  </poly>
  <poly id="south_31" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="248.59,-9.50 256.90,-9.50 256.90,-23.88 248.59,-23.88">
    <param key="height" value="13.6"/>
  </poly>
  <poly id="south_32" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="257.07,-10.50 268.46,-10.50 268.46,-21.86 257.07,-21.86">
    <param key="height" value="12.0"/>
  </poly>
  <poly id="south_33" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="268.68,-10.50 280.87,-10.50 280.87,-24.38 268.68,-24.38">
    <param key="height" value="14.3"/>
  </poly>
  <poly id="south_34" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="281.15,-12.50 302.04,-12.50 302.04,-24.75 281.15,-24.75">
    <param key="height" value="11.8"/>
  </poly>
  <poly id="south_35" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="302.48,-12.50 310.77,-12.50 310.77,-25.70 302.48,-25.70">
    <param key="height" value="12.8"/>
  </poly>
  <poly id="south_36" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="311.06,-11.50 320.49,-11.50 320.49,-25.07 311.06,-25.07">
    <param key="height" value="13.5"/>
  </poly>
  <poly id="south_37" type="building" color="0.7,0.45,0.35" fill="1" layer="1" shape="320.81,-9.50 338.76,-9.50 338.76,-19.51 320.81,-19.51">
    <param key="height" value="12.5"/>
  </poly>
</additional>
