<additional>
  <poly id="island" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="11.000,0.000 10.625,2.847 9.526,5.500 7.778,7.778 5.500,9.526 2.847,10.625 0.000,11.000 -2.847,10.625 -5.500,9.526 -7.778,7.778 -9.526,5.500 -10.625,2.847 -11.000,0.000 -10.625,-2.847 -9.526,-5.500 -7.778,-7.778 -5.500,-9.526 -2.847,-10.625 -0.000,-11.000 2.847,-10.625 5.500,-9.526 7.778,-7.778 9.526,-5.500 10.625,-2.847">
    <param key="height" value="9.0"/>
  </poly>
  <poly id="ne_corner" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.00,34.00 36.00,34.00 36.00,52.00 14.00,52.00">
    <param key="height" value="13.8"/>
  </poly>
  <poly id="ne_corner2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="34.00,14.00 52.00,14.00 52.00,32.00 34.00,32.00">
    <param key="height" value="12.3"/>
  </poly>
  <poly id="ne_x0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="60.00,14.31 77.32,14.31 77.32,33.45 60.00,33.45">
    <param key="height" value="17.0"/>
  </poly>
  <poly id="ne_x1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="86.85,14.31 108.52,14.31 108.52,31.62 86.85,31.62">
    <param key="height" value="18.5"/>
  </poly>
  <poly id="ne_x2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="119.14,12.62 149.92,12.62 149.92,27.01 119.14,27.01">
    <param key="height" value="8.4"/>
  </poly>
  <poly id="ne_x3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="161.16,14.48 178.51,14.48 178.51,31.03 161.16,31.03">
    <param key="height" value="7.0"/>
  </poly>
  <poly id="ne_x4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="190.35,15.36 205.01,15.36 205.01,34.03 190.35,34.03">
    <param key="height" value="9.5"/>
  </poly>
  <poly id="ne_x5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="216.27,14.68 244.92,14.68 244.92,25.93 216.27,25.93">
    <param key="height" value="8.0"/>
  </poly>
  <poly id="ne_y0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="12.21,60.00 32.01,60.00 32.01,87.78 12.21,87.78">
    <param key="height" value="11.1"/>
  </poly>
  <poly id="ne_y1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="15.55,97.98 27.37,97.98 27.37,124.14 15.55,124.14">
    <param key="height" value="19.5"/>
  </poly>
  <poly id="ne_y2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="13.63,131.15 30.31,131.15 30.31,148.07 13.63,148.07">
    <param key="height" value="16.6"/>
  </poly>
  <poly id="ne_y3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="12.54,157.01 22.76,157.01 22.76,178.90 12.54,178.90">
    <param key="height" value="13.3"/>
  </poly>
  <poly id="ne_y4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.16,190.18 31.60,190.18 31.60,212.70 14.16,212.70">
    <param key="height" value="20.1"/>
  </poly>
  <poly id="ne_y5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="12.26,223.25 23.65,223.25 23.65,243.69 12.26,243.69">
    <param key="height" value="6.6"/>
  </poly>
  <poly id="se_corner" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.00,-34.00 36.00,-34.00 36.00,-52.00 14.00,-52.00">
    <param key="height" value="18.7"/>
  </poly>
  <poly id="se_corner2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="34.00,-14.00 52.00,-14.00 52.00,-32.00 34.00,-32.00">
    <param key="height" value="17.5"/>
  </poly>
  <poly id="se_x0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="60.00,-12.51 76.19,-12.51 76.19,-29.12 60.00,-29.12">
    <param key="height" value="20.2"/>
  </poly>
  <poly id="se_x1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="86.74,-13.67 115.73,-13.67 115.73,-29.76 86.74,-29.76">
    <param key="height" value="19.6"/>
  </poly>
  <poly id="se_x2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="129.35,-14.93 148.19,-14.93 148.19,-29.31 129.35,-29.31">
    <param key="height" value="16.9"/>
  </poly>
  <poly id="se_x3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="156.29,-13.10 179.29,-13.10 179.29,-32.78 156.29,-32.78">
    <param key="height" value="9.4"/>
  </poly>
  <poly id="se_x4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="190.15,-13.30 209.69,-13.30 209.69,-32.28 190.15,-32.28">
    <param key="height" value="20.8"/>
  </poly>
  <poly id="se_x5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="217.49,-14.93 249.19,-14.93 249.19,-32.44 217.49,-32.44">
    <param key="height" value="9.4"/>
  </poly>
  <poly id="se_y0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.67,-60.00 26.47,-60.00 26.47,-74.62 14.67,-74.62">
    <param key="height" value="7.0"/>
  </poly>
  <poly id="se_y1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="13.32,-80.99 24.87,-80.99 24.87,-106.33 13.32,-106.33">
    <param key="height" value="9.7"/>
  </poly>
  <poly id="se_y2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.39,-117.09 34.37,-117.09 34.37,-133.46 14.39,-133.46">
    <param key="height" value="17.4"/>
  </poly>
  <poly id="se_y3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="15.57,-142.99 35.28,-142.99 35.28,-166.95 15.57,-166.95">
    <param key="height" value="19.2"/>
  </poly>
  <poly id="se_y4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.55,-171.24 33.97,-171.24 33.97,-197.04 14.55,-197.04">
    <param key="height" value="14.2"/>
  </poly>
  <poly id="se_y5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="15.13,-207.53 32.41,-207.53 32.41,-225.07 15.13,-225.07">
    <param key="height" value="7.1"/>
  </poly>
  <poly id="se_y6" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="14.73,-234.17 28.25,-234.17 28.25,-250.00 14.73,-250.00">
    <param key="height" value="20.8"/>
  </poly>
  <poly id="nw_corner" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.00,34.00 -36.00,34.00 -36.00,52.00 -14.00,52.00">
    <param key="height" value="13.1"/>
  </poly>
  <poly id="nw_corner2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-34.00,14.00 -52.00,14.00 -52.00,32.00 -34.00,32.00">
    <param key="height" value="11.5"/>
  </poly>
  <poly id="nw_x0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-60.00,15.32 -91.08,15.32 -91.08,31.44 -60.00,31.44">
    <param key="height" value="19.9"/>
  </poly>
  <poly id="nw_x1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-97.87,15.19 -123.62,15.19 -123.62,28.22 -97.87,28.22">
    <param key="height" value="17.1"/>
  </poly>
  <poly id="nw_x2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-130.01,12.93 -154.01,12.93 -154.01,28.87 -130.01,28.87">
    <param key="height" value="8.9"/>
  </poly>
  <poly id="nw_x3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-162.76,15.76 -178.20,15.76 -178.20,30.71 -162.76,30.71">
    <param key="height" value="19.2"/>
  </poly>
  <poly id="nw_x4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-182.74,14.83 -213.26,14.83 -213.26,32.00 -182.74,32.00">
    <param key="height" value="6.4"/>
  </poly>
  <poly id="nw_x5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-224.86,13.29 -242.76,13.29 -242.76,31.32 -224.86,31.32">
    <param key="height" value="11.9"/>
  </poly>
  <poly id="nw_y0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-15.49,60.00 -27.71,60.00 -27.71,91.35 -15.49,91.35">
    <param key="height" value="14.2"/>
  </poly>
  <poly id="nw_y1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-12.11,96.84 -27.42,96.84 -27.42,123.94 -12.11,123.94">
    <param key="height" value="19.2"/>
  </poly>
  <poly id="nw_y2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.91,130.65 -32.57,130.65 -32.57,145.13 -14.91,145.13">
    <param key="height" value="12.2"/>
  </poly>
  <poly id="nw_y3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.76,150.99 -30.62,150.99 -30.62,175.53 -14.76,175.53">
    <param key="height" value="13.8"/>
  </poly>
  <poly id="nw_y4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-12.72,185.21 -24.62,185.21 -24.62,213.62 -12.72,213.62">
    <param key="height" value="13.8"/>
  </poly>
  <poly id="nw_y5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-13.76,225.16 -32.29,225.16 -32.29,250.00 -13.76,250.00">
    <param key="height" value="17.4"/>
  </poly>
  <poly id="sw_corner" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.00,-34.00 -36.00,-34.00 -36.00,-52.00 -14.00,-52.00">
    <param key="height" value="13.9"/>
  </poly>
  <poly id="sw_corner2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-34.00,-14.00 -52.00,-14.00 -52.00,-32.00 -34.00,-32.00">
    <param key="height" value="10.7"/>
  </poly>
  <poly id="sw_x0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-60.00,-14.68 -90.71,-14.68 -90.71,-34.68 -60.00,-34.68">
    <param key="height" value="18.0"/>
  </poly>
  <poly id="sw_x1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-98.43,-13.48 -128.33,-13.48 -128.33,-24.33 -98.43,-24.33">
    <param key="height" value="11.6"/>
  </poly>
  <poly id="sw_x2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-140.97,-12.36 -158.43,-12.36 -158.43,-23.95 -140.97,-23.95">
    <param key="height" value="19.5"/>
  </poly>
  <poly id="sw_x3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-165.58,-15.35 -197.64,-15.35 -197.64,-28.48 -165.58,-28.48">
    <param key="height" value="9.1"/>
  </poly>
  <poly id="sw_x4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-210.67,-14.77 -244.14,-14.77 -244.14,-33.55 -210.67,-33.55">
    <param key="height" value="20.3"/>
  </poly>
  <poly id="sw_y0" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-15.40,-60.00 -28.15,-60.00 -28.15,-93.28 -15.40,-93.28">
    <param key="height" value="18.5"/>
  </poly>
  <poly id="sw_y1" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-13.89,-100.73 -32.89,-100.73 -32.89,-118.10 -13.89,-118.10">
    <param key="height" value="14.5"/>
  </poly>
  <poly id="sw_y2" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.74,-130.96 -27.27,-130.96 -27.27,-154.64 -14.74,-154.64">
    <param key="height" value="14.5"/>
  </poly>
  <poly id="sw_y3" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-12.98,-161.36 -32.02,-161.36 -32.02,-189.21 -12.98,-189.21">
    <param key="height" value="19.0"/>
  </poly>
  <poly id="sw_y4" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-14.66,-200.74 -26.59,-200.74 -26.59,-225.19 -14.66,-225.19">
    <param key="height" value="10.5"/>
  </poly>
  <poly id="sw_y5" type="building" color="0.55,0.55,0.6" fill="1" layer="1" shape="-12.37,-231.70 -25.08,-231.70 -25.08,-250.00 -12.37,-250.00">
    <param key="height" value="19.5"/>
  </poly>
</additional>
