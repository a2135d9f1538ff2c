<additional>
  <poly id="north_0" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-520.00,17.83 -477.25,17.83 -477.25,42.17 -520.00,42.17">
    <param key="height" value="22.2"/>
  </poly>
  <poly id="north_1" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-463.37,18.27 -435.66,18.27 -435.66,37.16 -463.37,37.16">
    <param key="height" value="9.2"/>
  </poly>
  <poly id="north_2" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-423.99,17.84 -402.36,17.84 -402.36,35.76 -423.99,35.76">
    <param key="height" value="7.4"/>
  </poly>
  <poly id="north_3" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-386.71,18.94 -359.07,18.94 -359.07,37.60 -386.71,37.60">
    <param key="height" value="19.5"/>
  </poly>
  <poly id="north_4" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-353.21,19.98 -314.72,19.98 -314.72,39.64 -353.21,39.64">
    <param key="height" value="18.2"/>
  </poly>
  <poly id="north_5" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-295.16,19.79 -269.27,19.79 -269.27,41.67 -295.16,41.67">
    <param key="height" value="13.3"/>
  </poly>
  <poly id="north_6" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-254.36,20.37 -229.93,20.37 -229.93,33.49 -254.36,33.49">
    <param key="height" value="15.1"/>
  </poly>
  <poly id="north_7" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-216.07,18.21 -187.65,18.21 -187.65,38.57 -216.07,38.57">
    <param key="height" value="10.1"/>
  </poly>
  <poly id="north_8" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-177.80,17.89 -138.32,17.89 -138.32,32.44 -177.80,32.44">
    <param key="height" value="8.9"/>
  </poly>
  <poly id="north_9" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-132.74,18.82 -109.47,18.82 -109.47,38.27 -132.74,38.27">
    <param key="height" value="21.0"/>
  </poly>
  <poly id="north_10" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-98.93,19.70 -75.27,19.70 -75.27,35.66 -98.93,35.66">
    <param key="height" value="20.2"/>
  </poly>
  <poly id="north_11" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-66.40,20.81 -48.18,20.81 -48.18,43.00 -66.40,43.00">
    <param key="height" value="19.0"/>
  </poly>
  <poly id="north_12" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-39.61,21.28 -8.25,21.28 -8.25,45.23 -39.61,45.23">
    <param key="height" value="17.1"/>
  </poly>
  <poly id="north_13" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-0.74,17.59 43.51,17.59 43.51,30.32 -0.74,30.32">
    <param key="height" value="14.1"/>
  </poly>
  <poly id="north_14" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="60.65,21.30 96.27,21.30 96.27,45.95 60.65,45.95">
    <param key="height" value="20.7"/>
  </poly>
  <poly id="north_15" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="109.35,21.40 154.00,21.40 154.00,43.13 109.35,43.13">
    <param key="height" value="12.9"/>
  </poly>
  <poly id="north_16" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="164.65,18.29 185.45,18.29 185.45,31.27 164.65,31.27">
    <param key="height" value="14.9"/>
  </poly>
  <poly id="north_17" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="204.45,19.62 247.97,19.62 247.97,34.42 204.45,34.42">
    <param key="height" value="8.8"/>
  </poly>
  <poly id="north_18" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="255.51,19.19 286.82,19.19 286.82,41.75 255.51,41.75">
    <param key="height" value="11.3"/>
  </poly>
  <poly id="north_19" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="305.34,20.76 333.68,20.76 333.68,37.21 305.34,37.21">
    <param key="height" value="22.2"/>
  </poly>
  <poly id="north_20" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="352.10,20.82 387.74,20.82 387.74,38.18 352.10,38.18">
    <param key="height" value="18.8"/>
  </poly>
  <poly id="north_21" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="402.33,20.59 424.48,20.59 424.48,36.42 402.33,36.42">
    <param key="height" value="14.0"/>
  </poly>
  <poly id="north_22" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="437.84,20.02 469.34,20.02 469.34,42.77 437.84,42.77">
    <param key="height" value="8.8"/>
  </poly>
  <poly id="north_23" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="479.32,21.31 511.10,21.31 511.10,44.17 479.32,44.17">
    <param key="height" value="11.2"/>
  </poly>
  <poly id="north_24" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="517.28,19.74 520.00,19.74 520.00,38.79 517.28,38.79">
    <param key="height" value="11.0"/>
  </poly>
  <poly id="south_0" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-520.00,-19.01 -491.51,-19.01 -491.51,-40.35 -520.00,-40.35">
    <param key="height" value="7.1"/>
  </poly>
  <poly id="south_1" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-474.73,-20.22 -455.47,-20.22 -455.47,-43.50 -474.73,-43.50">
    <param key="height" value="10.5"/>
  </poly>
  <poly id="south_2" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-447.87,-20.30 -419.40,-20.30 -419.40,-37.79 -447.87,-37.79">
    <param key="height" value="8.4"/>
  </poly>
  <poly id="south_3" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-407.19,-19.60 -371.52,-19.60 -371.52,-38.61 -407.19,-38.61">
    <param key="height" value="16.4"/>
  </poly>
  <poly id="south_4" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-362.06,-20.95 -320.09,-20.95 -320.09,-34.08 -362.06,-34.08">
    <param key="height" value="21.9"/>
  </poly>
  <poly id="south_5" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-307.63,-18.67 -269.32,-18.67 -269.32,-39.42 -307.63,-39.42">
    <param key="height" value="17.3"/>
  </poly>
  <poly id="south_6" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-259.52,-18.87 -234.04,-18.87 -234.04,-34.79 -259.52,-34.79">
    <param key="height" value="23.3"/>
  </poly>
  <poly id="south_7" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-223.23,-19.72 -195.64,-19.72 -195.64,-42.33 -223.23,-42.33">
    <param key="height" value="15.1"/>
  </poly>
  <poly id="south_8" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-186.81,-18.56 -163.47,-18.56 -163.47,-31.71 -186.81,-31.71">
    <param key="height" value="10.7"/>
  </poly>
  <poly id="south_9" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-145.68,-17.98 -115.61,-17.98 -115.61,-31.42 -145.68,-31.42">
    <param key="height" value="14.9"/>
  </poly>
  <poly id="south_10" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-102.12,-20.90 -73.85,-20.90 -73.85,-44.06 -102.12,-44.06">
    <param key="height" value="11.4"/>
  </poly>
  <poly id="south_11" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-65.14,-20.73 -20.66,-20.73 -20.66,-40.97 -65.14,-40.97">
    <param key="height" value="7.7"/>
  </poly>
  <poly id="south_12" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="-11.53,-17.86 14.34,-17.86 14.34,-31.77 -11.53,-31.77">
    <param key="height" value="21.2"/>
  </poly>
  <poly id="south_13" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="30.41,-17.81 57.29,-17.81 57.29,-38.65 30.41,-38.65">
    <param key="height" value="12.0"/>
  </poly>
  <poly id="south_14" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="76.01,-21.15 110.66,-21.15 110.66,-35.35 76.01,-35.35">
    <param key="height" value="23.6"/>
  </poly>
  <poly id="south_15" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="118.40,-20.43 133.97,-20.43 133.97,-40.37 118.40,-40.37">
    <param key="height" value="9.4"/>
  </poly>
  <poly id="south_16" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="146.00,-20.79 182.27,-20.79 182.27,-40.19 146.00,-40.19">
    <param key="height" value="20.1"/>
  </poly>
  <poly id="south_17" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="196.32,-17.87 229.06,-17.87 229.06,-34.12 196.32,-34.12">
    <param key="height" value="9.3"/>
  </poly>
  <poly id="south_18" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="246.91,-19.98 268.10,-19.98 268.10,-37.52 246.91,-37.52">
    <param key="height" value="12.4"/>
  </poly>
  <poly id="south_19" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="281.10,-20.10 321.87,-20.10 321.87,-37.77 281.10,-37.77">
    <param key="height" value="13.2"/>
  </poly>
  <poly id="south_20" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="338.04,-21.43 380.80,-21.43 380.80,-37.48 338.04,-37.48">
    <param key="height" value="22.1"/>
  </poly>
  <poly id="south_21" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="400.54,-20.82 419.41,-20.82 419.41,-37.77 400.54,-37.77">
    <param key="height" value="20.2"/>
  </poly>
  <poly id="south_22" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="425.01,-19.64 451.86,-19.64 451.86,-41.05 425.01,-41.05">
    <param key="height" value="19.9"/>
  </poly>
  <poly id="south_23" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="460.02,-19.21 487.22,-19.21 487.22,-31.97 460.02,-31.97">
    <param key="height" value="12.4"/>
  </poly>
  <poly id="south_24" type="building" color="0.6,0.5,0.4" fill="1" layer="1" shape="504.57,-18.76 520.00,-18.76 520.00,-36.15 504.57,-36.15">
    <param key="height" value="11.2"/>
  </poly>
</additional>
