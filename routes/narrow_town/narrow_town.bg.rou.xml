<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 06:36:10.963286 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="../grid_town/grid_town.net.xml"/>
    <output-trip-file value="narrow_town.bg.rou.trips.tmp.xml"/>
    <route-file value="narrow_town.bg.rou.xml"/>
    <prefix value="bg"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="5"/>
    <seed value="11"/>
    <min-distance value="300.0"/>
    <remove-loops value="True"/>
    <period value="0.6"/>
</configuration>
-->

<!-- generated on 2026-12-18T06:36:10.629606+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="../grid_town/grid_town.net.xml"/>
        <route-files value="narrow_town.bg.rou.trips.tmp.xml"/>
    </input>

    <output>
        <output-file value="narrow_town.bg.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <processing>
        <remove-loops value="true"/>
    </processing>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bg_passenger" vClass="passenger" accel="1.5" decel="2.0" sigma="0.5" desiredMaxSpeed="8.33"/>
    <vehicle id="bg0" type="bg_passenger" depart="0.00">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1" type="bg_passenger" depart="0.60">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg2" type="bg_passenger" depart="1.20">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg3" type="bg_passenger" depart="1.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4" type="bg_passenger" depart="2.40">
        <route edges="E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg5" type="bg_passenger" depart="3.00">
        <route edges="B3B2 B2A2 A2A3 A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg6" type="bg_passenger" depart="3.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg7" type="bg_passenger" depart="4.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg8" type="bg_passenger" depart="4.80">
        <route edges="D4D3 D3D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg9" type="bg_passenger" depart="5.40">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg10" type="bg_passenger" depart="6.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg11" type="bg_passenger" depart="6.60">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg12" type="bg_passenger" depart="7.20">
        <route edges="F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg13" type="bg_passenger" depart="7.80">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg14" type="bg_passenger" depart="8.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg15" type="bg_passenger" depart="9.00">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg16" type="bg_passenger" depart="9.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg17" type="bg_passenger" depart="10.20">
        <route edges="F2E2 E2D2 D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg18" type="bg_passenger" depart="10.80">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg19" type="bg_passenger" depart="11.40">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg20" type="bg_passenger" depart="12.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg21" type="bg_passenger" depart="12.60">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg22" type="bg_passenger" depart="13.20">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg23" type="bg_passenger" depart="13.80">
        <route edges="B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg24" type="bg_passenger" depart="14.40">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg25" type="bg_passenger" depart="15.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg26" type="bg_passenger" depart="15.60">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg27" type="bg_passenger" depart="16.20">
        <route edges="G5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg28" type="bg_passenger" depart="16.80">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg29" type="bg_passenger" depart="17.40">
        <route edges="F5F4 F4F3 F3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg30" type="bg_passenger" depart="18.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg31" type="bg_passenger" depart="18.60">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg32" type="bg_passenger" depart="19.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg33" type="bg_passenger" depart="19.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg34" type="bg_passenger" depart="20.40">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg35" type="bg_passenger" depart="21.00">
        <route edges="D6E6 E6F6 F6F5 F5G5"/>
    </vehicle>
    <vehicle id="bg36" type="bg_passenger" depart="21.60">
        <route edges="B5C5 C5C4 C4C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg37" type="bg_passenger" depart="22.20">
        <route edges="F0F1 F1F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg38" type="bg_passenger" depart="22.80">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg39" type="bg_passenger" depart="23.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg40" type="bg_passenger" depart="24.00">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg41" type="bg_passenger" depart="24.60">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg42" type="bg_passenger" depart="25.20">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4E4"/>
    </vehicle>
    <vehicle id="bg43" type="bg_passenger" depart="25.80">
        <route edges="B2C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg44" type="bg_passenger" depart="26.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg45" type="bg_passenger" depart="27.00">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg46" type="bg_passenger" depart="27.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg47" type="bg_passenger" depart="28.20">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg48" type="bg_passenger" depart="28.80">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg49" type="bg_passenger" depart="29.40">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg50" type="bg_passenger" depart="30.00">
        <route edges="E5E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg51" type="bg_passenger" depart="30.60">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg52" type="bg_passenger" depart="31.20">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg53" type="bg_passenger" depart="31.80">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg54" type="bg_passenger" depart="32.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg55" type="bg_passenger" depart="33.00">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg56" type="bg_passenger" depart="33.60">
        <route edges="C3D3 D3E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg57" type="bg_passenger" depart="34.20">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg58" type="bg_passenger" depart="34.80">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg59" type="bg_passenger" depart="35.40">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg60" type="bg_passenger" depart="36.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg61" type="bg_passenger" depart="36.60">
        <route edges="E6F6 F6F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg62" type="bg_passenger" depart="37.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg63" type="bg_passenger" depart="37.80">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg64" type="bg_passenger" depart="38.40">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg65" type="bg_passenger" depart="39.00">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg66" type="bg_passenger" depart="39.60">
        <route edges="E5E4 E4E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg67" type="bg_passenger" depart="40.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg68" type="bg_passenger" depart="40.80">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg69" type="bg_passenger" depart="41.40">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg70" type="bg_passenger" depart="42.00">
        <route edges="C2C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg71" type="bg_passenger" depart="42.60">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg72" type="bg_passenger" depart="43.20">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg73" type="bg_passenger" depart="43.80">
        <route edges="C0C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg74" type="bg_passenger" depart="44.40">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg75" type="bg_passenger" depart="45.00">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg76" type="bg_passenger" depart="45.60">
        <route edges="A4A5 A5B5 B5B4 B4B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg77" type="bg_passenger" depart="46.20">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg78" type="bg_passenger" depart="46.80">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg79" type="bg_passenger" depart="47.40">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg80" type="bg_passenger" depart="48.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg81" type="bg_passenger" depart="48.60">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg82" type="bg_passenger" depart="49.20">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg83" type="bg_passenger" depart="49.80">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg84" type="bg_passenger" depart="50.40">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg85" type="bg_passenger" depart="51.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg86" type="bg_passenger" depart="51.60">
        <route edges="G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg87" type="bg_passenger" depart="52.20">
        <route edges="B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg88" type="bg_passenger" depart="52.80">
        <route edges="E2E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg89" type="bg_passenger" depart="53.40">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg90" type="bg_passenger" depart="54.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg91" type="bg_passenger" depart="54.60">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg92" type="bg_passenger" depart="55.20">
        <route edges="E6E5 E5E4 E4E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg93" type="bg_passenger" depart="55.80">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg94" type="bg_passenger" depart="56.40">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg95" type="bg_passenger" depart="57.00">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg96" type="bg_passenger" depart="57.60">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg97" type="bg_passenger" depart="58.20">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg98" type="bg_passenger" depart="58.80">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg99" type="bg_passenger" depart="59.40">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg100" type="bg_passenger" depart="60.00">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg101" type="bg_passenger" depart="60.60">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg102" type="bg_passenger" depart="61.20">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg103" type="bg_passenger" depart="61.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg104" type="bg_passenger" depart="62.40">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg105" type="bg_passenger" depart="63.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg106" type="bg_passenger" depart="63.60">
        <route edges="F4G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg107" type="bg_passenger" depart="64.20">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg108" type="bg_passenger" depart="64.80">
        <route edges="F5E5 E5E4 E4E3 E3E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg109" type="bg_passenger" depart="65.40">
        <route edges="B4A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5E5"/>
    </vehicle>
    <vehicle id="bg110" type="bg_passenger" depart="66.00">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg111" type="bg_passenger" depart="66.60">
        <route edges="D6E6 E6E5 E5E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg112" type="bg_passenger" depart="67.20">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg113" type="bg_passenger" depart="67.80">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg114" type="bg_passenger" depart="68.40">
        <route edges="C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg115" type="bg_passenger" depart="69.00">
        <route edges="D6C6 C6C5 C5C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg116" type="bg_passenger" depart="69.60">
        <route edges="E5D5 D5C5 C5B5 B5A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg117" type="bg_passenger" depart="70.20">
        <route edges="G4F4 F4F3 F3F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg118" type="bg_passenger" depart="70.80">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg119" type="bg_passenger" depart="71.40">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg120" type="bg_passenger" depart="72.00">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg121" type="bg_passenger" depart="72.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg122" type="bg_passenger" depart="73.20">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg123" type="bg_passenger" depart="73.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg124" type="bg_passenger" depart="74.40">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg125" type="bg_passenger" depart="75.00">
        <route edges="D4D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg126" type="bg_passenger" depart="75.60">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg127" type="bg_passenger" depart="76.20">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg128" type="bg_passenger" depart="76.80">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg129" type="bg_passenger" depart="77.40">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg130" type="bg_passenger" depart="78.00">
        <route edges="F0F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg131" type="bg_passenger" depart="78.60">
        <route edges="G1F1 F1E1 E1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg132" type="bg_passenger" depart="79.20">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg133" type="bg_passenger" depart="79.80">
        <route edges="B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg134" type="bg_passenger" depart="80.40">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg135" type="bg_passenger" depart="81.00">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg136" type="bg_passenger" depart="81.60">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg137" type="bg_passenger" depart="82.20">
        <route edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg138" type="bg_passenger" depart="82.80">
        <route edges="C5D5 D5E5 E5E4 E4F4"/>
    </vehicle>
    <vehicle id="bg139" type="bg_passenger" depart="83.40">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg140" type="bg_passenger" depart="84.00">
        <route edges="E4E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg141" type="bg_passenger" depart="84.60">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg142" type="bg_passenger" depart="85.20">
        <route edges="D3D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg143" type="bg_passenger" depart="85.80">
        <route edges="A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg144" type="bg_passenger" depart="86.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg145" type="bg_passenger" depart="87.00">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg146" type="bg_passenger" depart="87.60">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg147" type="bg_passenger" depart="88.20">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg148" type="bg_passenger" depart="88.80">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg149" type="bg_passenger" depart="89.40">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg150" type="bg_passenger" depart="90.00">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg151" type="bg_passenger" depart="90.60">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3"/>
    </vehicle>
    <vehicle id="bg152" type="bg_passenger" depart="91.20">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg153" type="bg_passenger" depart="91.80">
        <route edges="E1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg154" type="bg_passenger" depart="92.40">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg155" type="bg_passenger" depart="93.00">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg156" type="bg_passenger" depart="93.60">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg157" type="bg_passenger" depart="94.20">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg158" type="bg_passenger" depart="94.80">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg159" type="bg_passenger" depart="95.40">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg160" type="bg_passenger" depart="96.00">
        <route edges="E6E5 E5E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg161" type="bg_passenger" depart="96.60">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg162" type="bg_passenger" depart="97.20">
        <route edges="B5A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg163" type="bg_passenger" depart="97.80">
        <route edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg164" type="bg_passenger" depart="98.40">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg165" type="bg_passenger" depart="99.00">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg166" type="bg_passenger" depart="99.60">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg167" type="bg_passenger" depart="100.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg168" type="bg_passenger" depart="100.80">
        <route edges="G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg169" type="bg_passenger" depart="101.40">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg170" type="bg_passenger" depart="102.00">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg171" type="bg_passenger" depart="102.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg172" type="bg_passenger" depart="103.20">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg173" type="bg_passenger" depart="103.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg174" type="bg_passenger" depart="104.40">
        <route edges="D4D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg175" type="bg_passenger" depart="105.00">
        <route edges="C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg176" type="bg_passenger" depart="105.60">
        <route edges="E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg177" type="bg_passenger" depart="106.20">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg178" type="bg_passenger" depart="106.80">
        <route edges="B5C5 C5C4 C4C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg179" type="bg_passenger" depart="107.40">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg180" type="bg_passenger" depart="108.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg181" type="bg_passenger" depart="108.60">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg182" type="bg_passenger" depart="109.20">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg183" type="bg_passenger" depart="109.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg184" type="bg_passenger" depart="110.40">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg185" type="bg_passenger" depart="111.00">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg186" type="bg_passenger" depart="111.60">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg187" type="bg_passenger" depart="112.20">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg188" type="bg_passenger" depart="112.80">
        <route edges="D4D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg189" type="bg_passenger" depart="113.40">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg190" type="bg_passenger" depart="114.00">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg191" type="bg_passenger" depart="114.60">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg192" type="bg_passenger" depart="115.20">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg193" type="bg_passenger" depart="115.80">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg194" type="bg_passenger" depart="116.40">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg195" type="bg_passenger" depart="117.00">
        <route edges="E4F4 F4F5 F5F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg196" type="bg_passenger" depart="117.60">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg197" type="bg_passenger" depart="118.20">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg198" type="bg_passenger" depart="118.80">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg199" type="bg_passenger" depart="119.40">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg200" type="bg_passenger" depart="120.00">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg201" type="bg_passenger" depart="120.60">
        <route edges="D5C5 C5B5 B5B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg202" type="bg_passenger" depart="121.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg203" type="bg_passenger" depart="121.80">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg204" type="bg_passenger" depart="122.40">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg205" type="bg_passenger" depart="123.00">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg206" type="bg_passenger" depart="123.60">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg207" type="bg_passenger" depart="124.20">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg208" type="bg_passenger" depart="124.80">
        <route edges="E3E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg209" type="bg_passenger" depart="125.40">
        <route edges="C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg210" type="bg_passenger" depart="126.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg211" type="bg_passenger" depart="126.60">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg212" type="bg_passenger" depart="127.20">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg213" type="bg_passenger" depart="127.80">
        <route edges="E4F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg214" type="bg_passenger" depart="128.40">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg215" type="bg_passenger" depart="129.00">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg216" type="bg_passenger" depart="129.60">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg217" type="bg_passenger" depart="130.20">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg218" type="bg_passenger" depart="130.80">
        <route edges="F3E3 E3D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg219" type="bg_passenger" depart="131.40">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg220" type="bg_passenger" depart="132.00">
        <route edges="B3B4 B4B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg221" type="bg_passenger" depart="132.60">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg222" type="bg_passenger" depart="133.20">
        <route edges="F4F5 F5F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg223" type="bg_passenger" depart="133.80">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg224" type="bg_passenger" depart="134.40">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg225" type="bg_passenger" depart="135.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg226" type="bg_passenger" depart="135.60">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg227" type="bg_passenger" depart="136.20">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg228" type="bg_passenger" depart="136.80">
        <route edges="D5D4 D4D3 D3D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg229" type="bg_passenger" depart="137.40">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg230" type="bg_passenger" depart="138.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg231" type="bg_passenger" depart="138.60">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg232" type="bg_passenger" depart="139.20">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg233" type="bg_passenger" depart="139.80">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg234" type="bg_passenger" depart="140.40">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4D4"/>
    </vehicle>
    <vehicle id="bg235" type="bg_passenger" depart="141.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg236" type="bg_passenger" depart="141.60">
        <route edges="F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg237" type="bg_passenger" depart="142.20">
        <route edges="F4F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg238" type="bg_passenger" depart="142.80">
        <route edges="F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg239" type="bg_passenger" depart="143.40">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg240" type="bg_passenger" depart="144.00">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg241" type="bg_passenger" depart="144.60">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg242" type="bg_passenger" depart="145.20">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg243" type="bg_passenger" depart="145.80">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg244" type="bg_passenger" depart="146.40">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg245" type="bg_passenger" depart="147.00">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg246" type="bg_passenger" depart="147.60">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg247" type="bg_passenger" depart="148.20">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg248" type="bg_passenger" depart="148.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg249" type="bg_passenger" depart="149.40">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg250" type="bg_passenger" depart="150.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg251" type="bg_passenger" depart="150.60">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg252" type="bg_passenger" depart="151.20">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg253" type="bg_passenger" depart="151.80">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg254" type="bg_passenger" depart="152.40">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg255" type="bg_passenger" depart="153.00">
        <route edges="F3E3 E3D3 D3C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg256" type="bg_passenger" depart="153.60">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg257" type="bg_passenger" depart="154.20">
        <route edges="E3E4 E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg258" type="bg_passenger" depart="154.80">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg259" type="bg_passenger" depart="155.40">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg260" type="bg_passenger" depart="156.00">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg261" type="bg_passenger" depart="156.60">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg262" type="bg_passenger" depart="157.20">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg263" type="bg_passenger" depart="157.80">
        <route edges="E2F2 F2G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg264" type="bg_passenger" depart="158.40">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4E4"/>
    </vehicle>
    <vehicle id="bg265" type="bg_passenger" depart="159.00">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg266" type="bg_passenger" depart="159.60">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg267" type="bg_passenger" depart="160.20">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg268" type="bg_passenger" depart="160.80">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5 A5B5"/>
    </vehicle>
    <vehicle id="bg269" type="bg_passenger" depart="161.40">
        <route edges="G4F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg270" type="bg_passenger" depart="162.00">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg271" type="bg_passenger" depart="162.60">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg272" type="bg_passenger" depart="163.20">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg273" type="bg_passenger" depart="163.80">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg274" type="bg_passenger" depart="164.40">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg275" type="bg_passenger" depart="165.00">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg276" type="bg_passenger" depart="165.60">
        <route edges="D2C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg277" type="bg_passenger" depart="166.20">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5E4 E4F4"/>
    </vehicle>
    <vehicle id="bg278" type="bg_passenger" depart="166.80">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg279" type="bg_passenger" depart="167.40">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg280" type="bg_passenger" depart="168.00">
        <route edges="E5F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4"/>
    </vehicle>
    <vehicle id="bg281" type="bg_passenger" depart="168.60">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg282" type="bg_passenger" depart="169.20">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg283" type="bg_passenger" depart="169.80">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg284" type="bg_passenger" depart="170.40">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg285" type="bg_passenger" depart="171.00">
        <route edges="B6B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg286" type="bg_passenger" depart="171.60">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg287" type="bg_passenger" depart="172.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg288" type="bg_passenger" depart="172.80">
        <route edges="E6E5 E5E4 E4E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg289" type="bg_passenger" depart="173.40">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg290" type="bg_passenger" depart="174.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg291" type="bg_passenger" depart="174.60">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg292" type="bg_passenger" depart="175.20">
        <route edges="F4F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg293" type="bg_passenger" depart="175.80">
        <route edges="G2F2 F2E2 E2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg294" type="bg_passenger" depart="176.40">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg295" type="bg_passenger" depart="177.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg296" type="bg_passenger" depart="177.60">
        <route edges="A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg297" type="bg_passenger" depart="178.20">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg298" type="bg_passenger" depart="178.80">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg299" type="bg_passenger" depart="179.40">
        <route edges="G1F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg300" type="bg_passenger" depart="180.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg301" type="bg_passenger" depart="180.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg302" type="bg_passenger" depart="181.20">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg303" type="bg_passenger" depart="181.80">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg304" type="bg_passenger" depart="182.40">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg305" type="bg_passenger" depart="183.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg306" type="bg_passenger" depart="183.60">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg307" type="bg_passenger" depart="184.20">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg308" type="bg_passenger" depart="184.80">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg309" type="bg_passenger" depart="185.40">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg310" type="bg_passenger" depart="186.00">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg311" type="bg_passenger" depart="186.60">
        <route edges="B5B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg312" type="bg_passenger" depart="187.20">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg313" type="bg_passenger" depart="187.80">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg314" type="bg_passenger" depart="188.40">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg315" type="bg_passenger" depart="189.00">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg316" type="bg_passenger" depart="189.60">
        <route edges="F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg317" type="bg_passenger" depart="190.20">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg318" type="bg_passenger" depart="190.80">
        <route edges="D6D5 D5D4 D4D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg319" type="bg_passenger" depart="191.40">
        <route edges="D6D5 D5D4 D4D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg320" type="bg_passenger" depart="192.00">
        <route edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg321" type="bg_passenger" depart="192.60">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg322" type="bg_passenger" depart="193.20">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg323" type="bg_passenger" depart="193.80">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg324" type="bg_passenger" depart="194.40">
        <route edges="D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg325" type="bg_passenger" depart="195.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg326" type="bg_passenger" depart="195.60">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg327" type="bg_passenger" depart="196.20">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg328" type="bg_passenger" depart="196.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg329" type="bg_passenger" depart="197.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg330" type="bg_passenger" depart="198.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg331" type="bg_passenger" depart="198.60">
        <route edges="D3D4 D4D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg332" type="bg_passenger" depart="199.20">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg333" type="bg_passenger" depart="199.80">
        <route edges="D4D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg334" type="bg_passenger" depart="200.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg335" type="bg_passenger" depart="201.00">
        <route edges="G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg336" type="bg_passenger" depart="201.60">
        <route edges="E3F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg337" type="bg_passenger" depart="202.20">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg338" type="bg_passenger" depart="202.80">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg339" type="bg_passenger" depart="203.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg340" type="bg_passenger" depart="204.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg341" type="bg_passenger" depart="204.60">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg342" type="bg_passenger" depart="205.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg343" type="bg_passenger" depart="205.80">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg344" type="bg_passenger" depart="206.40">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg345" type="bg_passenger" depart="207.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg346" type="bg_passenger" depart="207.60">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg347" type="bg_passenger" depart="208.20">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg348" type="bg_passenger" depart="208.80">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg349" type="bg_passenger" depart="209.40">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg350" type="bg_passenger" depart="210.00">
        <route edges="B3C3 C3D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg351" type="bg_passenger" depart="210.60">
        <route edges="B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg352" type="bg_passenger" depart="211.20">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg353" type="bg_passenger" depart="211.80">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg354" type="bg_passenger" depart="212.40">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg355" type="bg_passenger" depart="213.00">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg356" type="bg_passenger" depart="213.60">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg357" type="bg_passenger" depart="214.20">
        <route edges="E5F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg358" type="bg_passenger" depart="214.80">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg359" type="bg_passenger" depart="215.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg360" type="bg_passenger" depart="216.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg361" type="bg_passenger" depart="216.60">
        <route edges="G2G1 G1F1 F1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg362" type="bg_passenger" depart="217.20">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg363" type="bg_passenger" depart="217.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg364" type="bg_passenger" depart="218.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg365" type="bg_passenger" depart="219.00">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg366" type="bg_passenger" depart="219.60">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg367" type="bg_passenger" depart="220.20">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg368" type="bg_passenger" depart="220.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg369" type="bg_passenger" depart="221.40">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg370" type="bg_passenger" depart="222.00">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg371" type="bg_passenger" depart="222.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg372" type="bg_passenger" depart="223.20">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg373" type="bg_passenger" depart="223.80">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg374" type="bg_passenger" depart="224.40">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg375" type="bg_passenger" depart="225.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg376" type="bg_passenger" depart="225.60">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg377" type="bg_passenger" depart="226.20">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg378" type="bg_passenger" depart="226.80">
        <route edges="D0E0 E0F0 F0F1 F1G1"/>
    </vehicle>
    <vehicle id="bg379" type="bg_passenger" depart="227.40">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg380" type="bg_passenger" depart="228.00">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg381" type="bg_passenger" depart="228.60">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg382" type="bg_passenger" depart="229.20">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg383" type="bg_passenger" depart="229.80">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg384" type="bg_passenger" depart="230.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg385" type="bg_passenger" depart="231.00">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg386" type="bg_passenger" depart="231.60">
        <route edges="E2D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg387" type="bg_passenger" depart="232.20">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg388" type="bg_passenger" depart="232.80">
        <route edges="A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg389" type="bg_passenger" depart="233.40">
        <route edges="B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg390" type="bg_passenger" depart="234.00">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg391" type="bg_passenger" depart="234.60">
        <route edges="A3B3 B3C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg392" type="bg_passenger" depart="235.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg393" type="bg_passenger" depart="235.80">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg394" type="bg_passenger" depart="236.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg395" type="bg_passenger" depart="237.00">
        <route edges="D1D2 D2E2 E2F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg396" type="bg_passenger" depart="237.60">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg397" type="bg_passenger" depart="238.20">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg398" type="bg_passenger" depart="238.80">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg399" type="bg_passenger" depart="239.40">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg400" type="bg_passenger" depart="240.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg401" type="bg_passenger" depart="240.60">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3"/>
    </vehicle>
    <vehicle id="bg402" type="bg_passenger" depart="241.20">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg403" type="bg_passenger" depart="241.80">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg404" type="bg_passenger" depart="242.40">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg405" type="bg_passenger" depart="243.00">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg406" type="bg_passenger" depart="243.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg407" type="bg_passenger" depart="244.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4G4"/>
    </vehicle>
    <vehicle id="bg408" type="bg_passenger" depart="244.80">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg409" type="bg_passenger" depart="245.40">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg410" type="bg_passenger" depart="246.00">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg411" type="bg_passenger" depart="246.60">
        <route edges="E5D5 D5C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg412" type="bg_passenger" depart="247.20">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg413" type="bg_passenger" depart="247.80">
        <route edges="B3A3 A3A4 A4A5 A5A6 A6B6 B6C6"/>
    </vehicle>
    <vehicle id="bg414" type="bg_passenger" depart="248.40">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg415" type="bg_passenger" depart="249.00">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg416" type="bg_passenger" depart="249.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg417" type="bg_passenger" depart="250.20">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg418" type="bg_passenger" depart="250.80">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg419" type="bg_passenger" depart="251.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg420" type="bg_passenger" depart="252.00">
        <route edges="C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg421" type="bg_passenger" depart="252.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg422" type="bg_passenger" depart="253.20">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg423" type="bg_passenger" depart="253.80">
        <route edges="D4D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg424" type="bg_passenger" depart="254.40">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg425" type="bg_passenger" depart="255.00">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg426" type="bg_passenger" depart="255.60">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg427" type="bg_passenger" depart="256.20">
        <route edges="E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg428" type="bg_passenger" depart="256.80">
        <route edges="B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg429" type="bg_passenger" depart="257.40">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg430" type="bg_passenger" depart="258.00">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg431" type="bg_passenger" depart="258.60">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg432" type="bg_passenger" depart="259.20">
        <route edges="D6D5 D5D4 D4D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg433" type="bg_passenger" depart="259.80">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg434" type="bg_passenger" depart="260.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4F4"/>
    </vehicle>
    <vehicle id="bg435" type="bg_passenger" depart="261.00">
        <route edges="F5G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4"/>
    </vehicle>
    <vehicle id="bg436" type="bg_passenger" depart="261.60">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg437" type="bg_passenger" depart="262.20">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg438" type="bg_passenger" depart="262.80">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg439" type="bg_passenger" depart="263.40">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg440" type="bg_passenger" depart="264.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg441" type="bg_passenger" depart="264.60">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg442" type="bg_passenger" depart="265.20">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg443" type="bg_passenger" depart="265.80">
        <route edges="A3B3 B3C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg444" type="bg_passenger" depart="266.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg445" type="bg_passenger" depart="267.00">
        <route edges="E0E1 E1E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg446" type="bg_passenger" depart="267.60">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg447" type="bg_passenger" depart="268.20">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg448" type="bg_passenger" depart="268.80">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg449" type="bg_passenger" depart="269.40">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5E4 E4D4"/>
    </vehicle>
    <vehicle id="bg450" type="bg_passenger" depart="270.00">
        <route edges="E1F1 F1G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg451" type="bg_passenger" depart="270.60">
        <route edges="C4B4 B4B5 B5B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg452" type="bg_passenger" depart="271.20">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg453" type="bg_passenger" depart="271.80">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg454" type="bg_passenger" depart="272.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg455" type="bg_passenger" depart="273.00">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg456" type="bg_passenger" depart="273.60">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg457" type="bg_passenger" depart="274.20">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg458" type="bg_passenger" depart="274.80">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg459" type="bg_passenger" depart="275.40">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg460" type="bg_passenger" depart="276.00">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg461" type="bg_passenger" depart="276.60">
        <route edges="D6C6 C6C5 C5C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg462" type="bg_passenger" depart="277.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg463" type="bg_passenger" depart="277.80">
        <route edges="C3C4 C4C5 C5C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg464" type="bg_passenger" depart="278.40">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg465" type="bg_passenger" depart="279.00">
        <route edges="D3C3 C3C4 C4C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg466" type="bg_passenger" depart="279.60">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg467" type="bg_passenger" depart="280.20">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg468" type="bg_passenger" depart="280.80">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg469" type="bg_passenger" depart="281.40">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg470" type="bg_passenger" depart="282.00">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg471" type="bg_passenger" depart="282.60">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg472" type="bg_passenger" depart="283.20">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg473" type="bg_passenger" depart="283.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg474" type="bg_passenger" depart="284.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg475" type="bg_passenger" depart="285.00">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg476" type="bg_passenger" depart="285.60">
        <route edges="E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg477" type="bg_passenger" depart="286.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg478" type="bg_passenger" depart="286.80">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg479" type="bg_passenger" depart="287.40">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg480" type="bg_passenger" depart="288.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg481" type="bg_passenger" depart="288.60">
        <route edges="E4D4 D4C4 C4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg482" type="bg_passenger" depart="289.20">
        <route edges="B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg483" type="bg_passenger" depart="289.80">
        <route edges="E0E1 E1E2 E2E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg484" type="bg_passenger" depart="290.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg485" type="bg_passenger" depart="291.00">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg486" type="bg_passenger" depart="291.60">
        <route edges="G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg487" type="bg_passenger" depart="292.20">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg488" type="bg_passenger" depart="292.80">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg489" type="bg_passenger" depart="293.40">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg490" type="bg_passenger" depart="294.00">
        <route edges="D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg491" type="bg_passenger" depart="294.60">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg492" type="bg_passenger" depart="295.20">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg493" type="bg_passenger" depart="295.80">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg494" type="bg_passenger" depart="296.40">
        <route edges="F3E3 E3D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg495" type="bg_passenger" depart="297.00">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg496" type="bg_passenger" depart="297.60">
        <route edges="G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg497" type="bg_passenger" depart="298.20">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg498" type="bg_passenger" depart="298.80">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg499" type="bg_passenger" depart="299.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg500" type="bg_passenger" depart="300.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg501" type="bg_passenger" depart="300.60">
        <route edges="D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg502" type="bg_passenger" depart="301.20">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg503" type="bg_passenger" depart="301.80">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg504" type="bg_passenger" depart="302.40">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg505" type="bg_passenger" depart="303.00">
        <route edges="A3A4 A4A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg506" type="bg_passenger" depart="303.60">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg507" type="bg_passenger" depart="304.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg508" type="bg_passenger" depart="304.80">
        <route edges="E6E5 E5E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg509" type="bg_passenger" depart="305.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg510" type="bg_passenger" depart="306.00">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg511" type="bg_passenger" depart="306.60">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg512" type="bg_passenger" depart="307.20">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg513" type="bg_passenger" depart="307.80">
        <route edges="C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg514" type="bg_passenger" depart="308.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5B5"/>
    </vehicle>
    <vehicle id="bg515" type="bg_passenger" depart="309.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg516" type="bg_passenger" depart="309.60">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg517" type="bg_passenger" depart="310.20">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg518" type="bg_passenger" depart="310.80">
        <route edges="D6E6 E6E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg519" type="bg_passenger" depart="311.40">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg520" type="bg_passenger" depart="312.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg521" type="bg_passenger" depart="312.60">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg522" type="bg_passenger" depart="313.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg523" type="bg_passenger" depart="313.80">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg524" type="bg_passenger" depart="314.40">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg525" type="bg_passenger" depart="315.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg526" type="bg_passenger" depart="315.60">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg527" type="bg_passenger" depart="316.20">
        <route edges="B4A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg528" type="bg_passenger" depart="316.80">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg529" type="bg_passenger" depart="317.40">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg530" type="bg_passenger" depart="318.00">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg531" type="bg_passenger" depart="318.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg532" type="bg_passenger" depart="319.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg533" type="bg_passenger" depart="319.80">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg534" type="bg_passenger" depart="320.40">
        <route edges="E3D3 D3C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg535" type="bg_passenger" depart="321.00">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg536" type="bg_passenger" depart="321.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg537" type="bg_passenger" depart="322.20">
        <route edges="E3F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg538" type="bg_passenger" depart="322.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg539" type="bg_passenger" depart="323.40">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg540" type="bg_passenger" depart="324.00">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg541" type="bg_passenger" depart="324.60">
        <route edges="D2C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg542" type="bg_passenger" depart="325.20">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg543" type="bg_passenger" depart="325.80">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg544" type="bg_passenger" depart="326.40">
        <route edges="C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg545" type="bg_passenger" depart="327.00">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg546" type="bg_passenger" depart="327.60">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg547" type="bg_passenger" depart="328.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg548" type="bg_passenger" depart="328.80">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg549" type="bg_passenger" depart="329.40">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg550" type="bg_passenger" depart="330.00">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg551" type="bg_passenger" depart="330.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg552" type="bg_passenger" depart="331.20">
        <route edges="F2F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg553" type="bg_passenger" depart="331.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg554" type="bg_passenger" depart="332.40">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg555" type="bg_passenger" depart="333.00">
        <route edges="D5D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg556" type="bg_passenger" depart="333.60">
        <route edges="F2G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg557" type="bg_passenger" depart="334.20">
        <route edges="A2A3 A3B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg558" type="bg_passenger" depart="334.80">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg559" type="bg_passenger" depart="335.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg560" type="bg_passenger" depart="336.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg561" type="bg_passenger" depart="336.60">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg562" type="bg_passenger" depart="337.20">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg563" type="bg_passenger" depart="337.80">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg564" type="bg_passenger" depart="338.40">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg565" type="bg_passenger" depart="339.00">
        <route edges="G6G5 G5F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg566" type="bg_passenger" depart="339.60">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg567" type="bg_passenger" depart="340.20">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg568" type="bg_passenger" depart="340.80">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg569" type="bg_passenger" depart="341.40">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg570" type="bg_passenger" depart="342.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg571" type="bg_passenger" depart="342.60">
        <route edges="D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg572" type="bg_passenger" depart="343.20">
        <route edges="C3C4 C4C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg573" type="bg_passenger" depart="343.80">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg574" type="bg_passenger" depart="344.40">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg575" type="bg_passenger" depart="345.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg576" type="bg_passenger" depart="345.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg577" type="bg_passenger" depart="346.20">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg578" type="bg_passenger" depart="346.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg579" type="bg_passenger" depart="347.40">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg580" type="bg_passenger" depart="348.00">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg581" type="bg_passenger" depart="348.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg582" type="bg_passenger" depart="349.20">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg583" type="bg_passenger" depart="349.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg584" type="bg_passenger" depart="350.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg585" type="bg_passenger" depart="351.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg586" type="bg_passenger" depart="351.60">
        <route edges="A5A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg587" type="bg_passenger" depart="352.20">
        <route edges="E4D4 D4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg588" type="bg_passenger" depart="352.80">
        <route edges="G0G1 G1G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg589" type="bg_passenger" depart="353.40">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg590" type="bg_passenger" depart="354.00">
        <route edges="D2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg591" type="bg_passenger" depart="354.60">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg592" type="bg_passenger" depart="355.20">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg593" type="bg_passenger" depart="355.80">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg594" type="bg_passenger" depart="356.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg595" type="bg_passenger" depart="357.00">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg596" type="bg_passenger" depart="357.60">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg597" type="bg_passenger" depart="358.20">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg598" type="bg_passenger" depart="358.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg599" type="bg_passenger" depart="359.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg600" type="bg_passenger" depart="360.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg601" type="bg_passenger" depart="360.60">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg602" type="bg_passenger" depart="361.20">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg603" type="bg_passenger" depart="361.80">
        <route edges="C1C2 C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg604" type="bg_passenger" depart="362.40">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg605" type="bg_passenger" depart="363.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg606" type="bg_passenger" depart="363.60">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg607" type="bg_passenger" depart="364.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg608" type="bg_passenger" depart="364.80">
        <route edges="C6C5 C5C4 C4C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg609" type="bg_passenger" depart="365.40">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg610" type="bg_passenger" depart="366.00">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg611" type="bg_passenger" depart="366.60">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg612" type="bg_passenger" depart="367.20">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg613" type="bg_passenger" depart="367.80">
        <route edges="G5F5 F5E5 E5E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg614" type="bg_passenger" depart="368.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg615" type="bg_passenger" depart="369.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg616" type="bg_passenger" depart="369.60">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg617" type="bg_passenger" depart="370.20">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg618" type="bg_passenger" depart="370.80">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg619" type="bg_passenger" depart="371.40">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg620" type="bg_passenger" depart="372.00">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg621" type="bg_passenger" depart="372.60">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg622" type="bg_passenger" depart="373.20">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg623" type="bg_passenger" depart="373.80">
        <route edges="E3E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg624" type="bg_passenger" depart="374.40">
        <route edges="G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg625" type="bg_passenger" depart="375.00">
        <route edges="D3D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg626" type="bg_passenger" depart="375.60">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg627" type="bg_passenger" depart="376.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg628" type="bg_passenger" depart="376.80">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg629" type="bg_passenger" depart="377.40">
        <route edges="D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg630" type="bg_passenger" depart="378.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg631" type="bg_passenger" depart="378.60">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg632" type="bg_passenger" depart="379.20">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg633" type="bg_passenger" depart="379.80">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg634" type="bg_passenger" depart="380.40">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg635" type="bg_passenger" depart="381.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg636" type="bg_passenger" depart="381.60">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg637" type="bg_passenger" depart="382.20">
        <route edges="D4C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg638" type="bg_passenger" depart="382.80">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg639" type="bg_passenger" depart="383.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg640" type="bg_passenger" depart="384.00">
        <route edges="F2G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg641" type="bg_passenger" depart="384.60">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg642" type="bg_passenger" depart="385.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg643" type="bg_passenger" depart="385.80">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg644" type="bg_passenger" depart="386.40">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg645" type="bg_passenger" depart="387.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg646" type="bg_passenger" depart="387.60">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg647" type="bg_passenger" depart="388.20">
        <route edges="D5D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg648" type="bg_passenger" depart="388.80">
        <route edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg649" type="bg_passenger" depart="389.40">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg650" type="bg_passenger" depart="390.00">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg651" type="bg_passenger" depart="390.60">
        <route edges="E4E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg652" type="bg_passenger" depart="391.20">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg653" type="bg_passenger" depart="391.80">
        <route edges="F2F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg654" type="bg_passenger" depart="392.40">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg655" type="bg_passenger" depart="393.00">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg656" type="bg_passenger" depart="393.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg657" type="bg_passenger" depart="394.20">
        <route edges="E3F3 F3F4 F4F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg658" type="bg_passenger" depart="394.80">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg659" type="bg_passenger" depart="395.40">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg660" type="bg_passenger" depart="396.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg661" type="bg_passenger" depart="396.60">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg662" type="bg_passenger" depart="397.20">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg663" type="bg_passenger" depart="397.80">
        <route edges="E4E3 E3E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg664" type="bg_passenger" depart="398.40">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg665" type="bg_passenger" depart="399.00">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg666" type="bg_passenger" depart="399.60">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg667" type="bg_passenger" depart="400.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg668" type="bg_passenger" depart="400.80">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg669" type="bg_passenger" depart="401.40">
        <route edges="E0E1 E1E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg670" type="bg_passenger" depart="402.00">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg671" type="bg_passenger" depart="402.60">
        <route edges="E5E4 E4D4 D4C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg672" type="bg_passenger" depart="403.20">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg673" type="bg_passenger" depart="403.80">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg674" type="bg_passenger" depart="404.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg675" type="bg_passenger" depart="405.00">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg676" type="bg_passenger" depart="405.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg677" type="bg_passenger" depart="406.20">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg678" type="bg_passenger" depart="406.80">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg679" type="bg_passenger" depart="407.40">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg680" type="bg_passenger" depart="408.00">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg681" type="bg_passenger" depart="408.60">
        <route edges="B3C3 C3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg682" type="bg_passenger" depart="409.20">
        <route edges="E1E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg683" type="bg_passenger" depart="409.80">
        <route edges="G3G4 G4G5 G5G6 G6F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg684" type="bg_passenger" depart="410.40">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg685" type="bg_passenger" depart="411.00">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg686" type="bg_passenger" depart="411.60">
        <route edges="D5C5 C5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg687" type="bg_passenger" depart="412.20">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg688" type="bg_passenger" depart="412.80">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg689" type="bg_passenger" depart="413.40">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg690" type="bg_passenger" depart="414.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg691" type="bg_passenger" depart="414.60">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg692" type="bg_passenger" depart="415.20">
        <route edges="F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg693" type="bg_passenger" depart="415.80">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg694" type="bg_passenger" depart="416.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg695" type="bg_passenger" depart="417.00">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg696" type="bg_passenger" depart="417.60">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg697" type="bg_passenger" depart="418.20">
        <route edges="C4C5 C5C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg698" type="bg_passenger" depart="418.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg699" type="bg_passenger" depart="419.40">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg700" type="bg_passenger" depart="420.00">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg701" type="bg_passenger" depart="420.60">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg702" type="bg_passenger" depart="421.20">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg703" type="bg_passenger" depart="421.80">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg704" type="bg_passenger" depart="422.40">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg705" type="bg_passenger" depart="423.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg706" type="bg_passenger" depart="423.60">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg707" type="bg_passenger" depart="424.20">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg708" type="bg_passenger" depart="424.80">
        <route edges="F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg709" type="bg_passenger" depart="425.40">
        <route edges="D4D3 D3C3 C3B3 B3A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg710" type="bg_passenger" depart="426.00">
        <route edges="D4D5 D5C5 C5B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg711" type="bg_passenger" depart="426.60">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg712" type="bg_passenger" depart="427.20">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg713" type="bg_passenger" depart="427.80">
        <route edges="G5F5 F5E5 E5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg714" type="bg_passenger" depart="428.40">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg715" type="bg_passenger" depart="429.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg716" type="bg_passenger" depart="429.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg717" type="bg_passenger" depart="430.20">
        <route edges="D4D3 D3E3 E3F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg718" type="bg_passenger" depart="430.80">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg719" type="bg_passenger" depart="431.40">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg720" type="bg_passenger" depart="432.00">
        <route edges="A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg721" type="bg_passenger" depart="432.60">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg722" type="bg_passenger" depart="433.20">
        <route edges="F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg723" type="bg_passenger" depart="433.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1G1"/>
    </vehicle>
    <vehicle id="bg724" type="bg_passenger" depart="434.40">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg725" type="bg_passenger" depart="435.00">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg726" type="bg_passenger" depart="435.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg727" type="bg_passenger" depart="436.20">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg728" type="bg_passenger" depart="436.80">
        <route edges="B6B5 B5B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg729" type="bg_passenger" depart="437.40">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg730" type="bg_passenger" depart="438.00">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg731" type="bg_passenger" depart="438.60">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg732" type="bg_passenger" depart="439.20">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg733" type="bg_passenger" depart="439.80">
        <route edges="C6C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg734" type="bg_passenger" depart="440.40">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg735" type="bg_passenger" depart="441.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg736" type="bg_passenger" depart="441.60">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg737" type="bg_passenger" depart="442.20">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg738" type="bg_passenger" depart="442.80">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg739" type="bg_passenger" depart="443.40">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg740" type="bg_passenger" depart="444.00">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg741" type="bg_passenger" depart="444.60">
        <route edges="B4A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg742" type="bg_passenger" depart="445.20">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg743" type="bg_passenger" depart="445.80">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg744" type="bg_passenger" depart="446.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg745" type="bg_passenger" depart="447.00">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg746" type="bg_passenger" depart="447.60">
        <route edges="G3G4 G4F4 F4E4 E4E3 E3E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg747" type="bg_passenger" depart="448.20">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg748" type="bg_passenger" depart="448.80">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg749" type="bg_passenger" depart="449.40">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg750" type="bg_passenger" depart="450.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg751" type="bg_passenger" depart="450.60">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg752" type="bg_passenger" depart="451.20">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg753" type="bg_passenger" depart="451.80">
        <route edges="C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg754" type="bg_passenger" depart="452.40">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg755" type="bg_passenger" depart="453.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg756" type="bg_passenger" depart="453.60">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg757" type="bg_passenger" depart="454.20">
        <route edges="F5E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg758" type="bg_passenger" depart="454.80">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg759" type="bg_passenger" depart="455.40">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg760" type="bg_passenger" depart="456.00">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg761" type="bg_passenger" depart="456.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg762" type="bg_passenger" depart="457.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg763" type="bg_passenger" depart="457.80">
        <route edges="D2C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg764" type="bg_passenger" depart="458.40">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg765" type="bg_passenger" depart="459.00">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg766" type="bg_passenger" depart="459.60">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg767" type="bg_passenger" depart="460.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg768" type="bg_passenger" depart="460.80">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg769" type="bg_passenger" depart="461.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg770" type="bg_passenger" depart="462.00">
        <route edges="D3E3 E3F3 F3G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg771" type="bg_passenger" depart="462.60">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg772" type="bg_passenger" depart="463.20">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg773" type="bg_passenger" depart="463.80">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg774" type="bg_passenger" depart="464.40">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4F4"/>
    </vehicle>
    <vehicle id="bg775" type="bg_passenger" depart="465.00">
        <route edges="C3C4 C4C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg776" type="bg_passenger" depart="465.60">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg777" type="bg_passenger" depart="466.20">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg778" type="bg_passenger" depart="466.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg779" type="bg_passenger" depart="467.40">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg780" type="bg_passenger" depart="468.00">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg781" type="bg_passenger" depart="468.60">
        <route edges="F3E3 E3D3 D3C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg782" type="bg_passenger" depart="469.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg783" type="bg_passenger" depart="469.80">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg784" type="bg_passenger" depart="470.40">
        <route edges="D5E5 E5F5 F5G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg785" type="bg_passenger" depart="471.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg786" type="bg_passenger" depart="471.60">
        <route edges="G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg787" type="bg_passenger" depart="472.20">
        <route edges="E4F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg788" type="bg_passenger" depart="472.80">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg789" type="bg_passenger" depart="473.40">
        <route edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg790" type="bg_passenger" depart="474.00">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg791" type="bg_passenger" depart="474.60">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg792" type="bg_passenger" depart="475.20">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg793" type="bg_passenger" depart="475.80">
        <route edges="G2G3 G3F3 F3E3 E3D3"/>
    </vehicle>
    <vehicle id="bg794" type="bg_passenger" depart="476.40">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg795" type="bg_passenger" depart="477.00">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg796" type="bg_passenger" depart="477.60">
        <route edges="F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg797" type="bg_passenger" depart="478.20">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg798" type="bg_passenger" depart="478.80">
        <route edges="F1F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg799" type="bg_passenger" depart="479.40">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg800" type="bg_passenger" depart="480.00">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg801" type="bg_passenger" depart="480.60">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg802" type="bg_passenger" depart="481.20">
        <route edges="F2F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6"/>
    </vehicle>
    <vehicle id="bg803" type="bg_passenger" depart="481.80">
        <route edges="D6D5 D5D4 D4D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg804" type="bg_passenger" depart="482.40">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg805" type="bg_passenger" depart="483.00">
        <route edges="E4F4 F4G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg806" type="bg_passenger" depart="483.60">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg807" type="bg_passenger" depart="484.20">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg808" type="bg_passenger" depart="484.80">
        <route edges="G3G4 G4F4 F4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg809" type="bg_passenger" depart="485.40">
        <route edges="G4G3 G3G2 G2F2 F2E2"/>
    </vehicle>
    <vehicle id="bg810" type="bg_passenger" depart="486.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg811" type="bg_passenger" depart="486.60">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg812" type="bg_passenger" depart="487.20">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg813" type="bg_passenger" depart="487.80">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg814" type="bg_passenger" depart="488.40">
        <route edges="B5B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg815" type="bg_passenger" depart="489.00">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg816" type="bg_passenger" depart="489.60">
        <route edges="G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg817" type="bg_passenger" depart="490.20">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg818" type="bg_passenger" depart="490.80">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg819" type="bg_passenger" depart="491.40">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg820" type="bg_passenger" depart="492.00">
        <route edges="D5C5 C5C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg821" type="bg_passenger" depart="492.60">
        <route edges="D4D5 D5C5 C5B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg822" type="bg_passenger" depart="493.20">
        <route edges="F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg823" type="bg_passenger" depart="493.80">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg824" type="bg_passenger" depart="494.40">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg825" type="bg_passenger" depart="495.00">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg826" type="bg_passenger" depart="495.60">
        <route edges="F1F2 F2F3 F3E3 E3D3"/>
    </vehicle>
    <vehicle id="bg827" type="bg_passenger" depart="496.20">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg828" type="bg_passenger" depart="496.80">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg829" type="bg_passenger" depart="497.40">
        <route edges="D2D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg830" type="bg_passenger" depart="498.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg831" type="bg_passenger" depart="498.60">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg832" type="bg_passenger" depart="499.20">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg833" type="bg_passenger" depart="499.80">
        <route edges="D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg834" type="bg_passenger" depart="500.40">
        <route edges="C5D5 D5E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg835" type="bg_passenger" depart="501.00">
        <route edges="E4E5 E5F5 F5F4 F4F3 F3F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg836" type="bg_passenger" depart="501.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg837" type="bg_passenger" depart="502.20">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg838" type="bg_passenger" depart="502.80">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg839" type="bg_passenger" depart="503.40">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg840" type="bg_passenger" depart="504.00">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg841" type="bg_passenger" depart="504.60">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg842" type="bg_passenger" depart="505.20">
        <route edges="D3E3 E3E4 E4E5 E5E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg843" type="bg_passenger" depart="505.80">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg844" type="bg_passenger" depart="506.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg845" type="bg_passenger" depart="507.00">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg846" type="bg_passenger" depart="507.60">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg847" type="bg_passenger" depart="508.20">
        <route edges="E2D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg848" type="bg_passenger" depart="508.80">
        <route edges="C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg849" type="bg_passenger" depart="509.40">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg850" type="bg_passenger" depart="510.00">
        <route edges="C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg851" type="bg_passenger" depart="510.60">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg852" type="bg_passenger" depart="511.20">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg853" type="bg_passenger" depart="511.80">
        <route edges="E6E5 E5E4 E4E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg854" type="bg_passenger" depart="512.40">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg855" type="bg_passenger" depart="513.00">
        <route edges="D5C5 C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4"/>
    </vehicle>
    <vehicle id="bg856" type="bg_passenger" depart="513.60">
        <route edges="C3C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg857" type="bg_passenger" depart="514.20">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg858" type="bg_passenger" depart="514.80">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg859" type="bg_passenger" depart="515.40">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg860" type="bg_passenger" depart="516.00">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg861" type="bg_passenger" depart="516.60">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg862" type="bg_passenger" depart="517.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg863" type="bg_passenger" depart="517.80">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg864" type="bg_passenger" depart="518.40">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg865" type="bg_passenger" depart="519.00">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg866" type="bg_passenger" depart="519.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg867" type="bg_passenger" depart="520.20">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg868" type="bg_passenger" depart="520.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg869" type="bg_passenger" depart="521.40">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg870" type="bg_passenger" depart="522.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg871" type="bg_passenger" depart="522.60">
        <route edges="G0G1 G1G2 G2F2 F2E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg872" type="bg_passenger" depart="523.20">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg873" type="bg_passenger" depart="523.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg874" type="bg_passenger" depart="524.40">
        <route edges="D4E4 E4F4 F4G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg875" type="bg_passenger" depart="525.00">
        <route edges="D6D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg876" type="bg_passenger" depart="525.60">
        <route edges="C3D3 D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg877" type="bg_passenger" depart="526.20">
        <route edges="A4A5 A5B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg878" type="bg_passenger" depart="526.80">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg879" type="bg_passenger" depart="527.40">
        <route edges="D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg880" type="bg_passenger" depart="528.00">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg881" type="bg_passenger" depart="528.60">
        <route edges="B5C5 C5C4 C4C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg882" type="bg_passenger" depart="529.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg883" type="bg_passenger" depart="529.80">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg884" type="bg_passenger" depart="530.40">
        <route edges="E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg885" type="bg_passenger" depart="531.00">
        <route edges="F3G3 G3G4 G4G5 G5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg886" type="bg_passenger" depart="531.60">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg887" type="bg_passenger" depart="532.20">
        <route edges="E5E4 E4E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg888" type="bg_passenger" depart="532.80">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg889" type="bg_passenger" depart="533.40">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg890" type="bg_passenger" depart="534.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg891" type="bg_passenger" depart="534.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg892" type="bg_passenger" depart="535.20">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg893" type="bg_passenger" depart="535.80">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg894" type="bg_passenger" depart="536.40">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg895" type="bg_passenger" depart="537.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg896" type="bg_passenger" depart="537.60">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg897" type="bg_passenger" depart="538.20">
        <route edges="E5E6 E6D6 D6C6 C6C5 C5C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg898" type="bg_passenger" depart="538.80">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg899" type="bg_passenger" depart="539.40">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg900" type="bg_passenger" depart="540.00">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg901" type="bg_passenger" depart="540.60">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg902" type="bg_passenger" depart="541.20">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg903" type="bg_passenger" depart="541.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg904" type="bg_passenger" depart="542.40">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg905" type="bg_passenger" depart="543.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg906" type="bg_passenger" depart="543.60">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg907" type="bg_passenger" depart="544.20">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg908" type="bg_passenger" depart="544.80">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg909" type="bg_passenger" depart="545.40">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg910" type="bg_passenger" depart="546.00">
        <route edges="F5E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg911" type="bg_passenger" depart="546.60">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg912" type="bg_passenger" depart="547.20">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg913" type="bg_passenger" depart="547.80">
        <route edges="G2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg914" type="bg_passenger" depart="548.40">
        <route edges="G5F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg915" type="bg_passenger" depart="549.00">
        <route edges="D4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg916" type="bg_passenger" depart="549.60">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg917" type="bg_passenger" depart="550.20">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg918" type="bg_passenger" depart="550.80">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg919" type="bg_passenger" depart="551.40">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg920" type="bg_passenger" depart="552.00">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg921" type="bg_passenger" depart="552.60">
        <route edges="D6C6 C6C5 C5C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg922" type="bg_passenger" depart="553.20">
        <route edges="D0E0 E0F0 F0F1 F1F2"/>
    </vehicle>
    <vehicle id="bg923" type="bg_passenger" depart="553.80">
        <route edges="B2C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg924" type="bg_passenger" depart="554.40">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg925" type="bg_passenger" depart="555.00">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg926" type="bg_passenger" depart="555.60">
        <route edges="D5D4 D4D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg927" type="bg_passenger" depart="556.20">
        <route edges="E0D0 D0D1 D1D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg928" type="bg_passenger" depart="556.80">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg929" type="bg_passenger" depart="557.40">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg930" type="bg_passenger" depart="558.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg931" type="bg_passenger" depart="558.60">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg932" type="bg_passenger" depart="559.20">
        <route edges="D5E5 E5E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg933" type="bg_passenger" depart="559.80">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg934" type="bg_passenger" depart="560.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg935" type="bg_passenger" depart="561.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg936" type="bg_passenger" depart="561.60">
        <route edges="D2D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg937" type="bg_passenger" depart="562.20">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg938" type="bg_passenger" depart="562.80">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg939" type="bg_passenger" depart="563.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg940" type="bg_passenger" depart="564.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg941" type="bg_passenger" depart="564.60">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg942" type="bg_passenger" depart="565.20">
        <route edges="D3D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg943" type="bg_passenger" depart="565.80">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg944" type="bg_passenger" depart="566.40">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg945" type="bg_passenger" depart="567.00">
        <route edges="G5G4 G4F4 F4E4 E4D4"/>
    </vehicle>
    <vehicle id="bg946" type="bg_passenger" depart="567.60">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg947" type="bg_passenger" depart="568.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg948" type="bg_passenger" depart="568.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg949" type="bg_passenger" depart="569.40">
        <route edges="E0F0 F0G0 G0G1 G1G2"/>
    </vehicle>
    <vehicle id="bg950" type="bg_passenger" depart="570.00">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg951" type="bg_passenger" depart="570.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg952" type="bg_passenger" depart="571.20">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg953" type="bg_passenger" depart="571.80">
        <route edges="E2D2 D2D1 D1D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg954" type="bg_passenger" depart="572.40">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg955" type="bg_passenger" depart="573.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg956" type="bg_passenger" depart="573.60">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg957" type="bg_passenger" depart="574.20">
        <route edges="A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg958" type="bg_passenger" depart="574.80">
        <route edges="F5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg959" type="bg_passenger" depart="575.40">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg960" type="bg_passenger" depart="576.00">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg961" type="bg_passenger" depart="576.60">
        <route edges="B3B4 B4B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg962" type="bg_passenger" depart="577.20">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg963" type="bg_passenger" depart="577.80">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg964" type="bg_passenger" depart="578.40">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg965" type="bg_passenger" depart="579.00">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg966" type="bg_passenger" depart="579.60">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg967" type="bg_passenger" depart="580.20">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg968" type="bg_passenger" depart="580.80">
        <route edges="C4C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg969" type="bg_passenger" depart="581.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg970" type="bg_passenger" depart="582.00">
        <route edges="E5E4 E4E3 E3E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg971" type="bg_passenger" depart="582.60">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg972" type="bg_passenger" depart="583.20">
        <route edges="F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg973" type="bg_passenger" depart="583.80">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4"/>
    </vehicle>
    <vehicle id="bg974" type="bg_passenger" depart="584.40">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg975" type="bg_passenger" depart="585.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg976" type="bg_passenger" depart="585.60">
        <route edges="G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg977" type="bg_passenger" depart="586.20">
        <route edges="D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg978" type="bg_passenger" depart="586.80">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg979" type="bg_passenger" depart="587.40">
        <route edges="D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg980" type="bg_passenger" depart="588.00">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg981" type="bg_passenger" depart="588.60">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg982" type="bg_passenger" depart="589.20">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg983" type="bg_passenger" depart="589.80">
        <route edges="B6C6 C6C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg984" type="bg_passenger" depart="590.40">
        <route edges="E5D5 D5C5 C5B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg985" type="bg_passenger" depart="591.00">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg986" type="bg_passenger" depart="591.60">
        <route edges="D5E5 E5E4 E4E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg987" type="bg_passenger" depart="592.20">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg988" type="bg_passenger" depart="592.80">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg989" type="bg_passenger" depart="593.40">
        <route edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg990" type="bg_passenger" depart="594.00">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4"/>
    </vehicle>
    <vehicle id="bg991" type="bg_passenger" depart="594.60">
        <route edges="D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg992" type="bg_passenger" depart="595.20">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg993" type="bg_passenger" depart="595.80">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg994" type="bg_passenger" depart="596.40">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg995" type="bg_passenger" depart="597.00">
        <route edges="F2F1 F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg996" type="bg_passenger" depart="597.60">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg997" type="bg_passenger" depart="598.20">
        <route edges="C6C5 C5C4 C4C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg998" type="bg_passenger" depart="598.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg999" type="bg_passenger" depart="599.40">
        <route edges="E2F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1000" type="bg_passenger" depart="600.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1001" type="bg_passenger" depart="600.60">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1002" type="bg_passenger" depart="601.20">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1003" type="bg_passenger" depart="601.80">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1004" type="bg_passenger" depart="602.40">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1005" type="bg_passenger" depart="603.00">
        <route edges="B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1006" type="bg_passenger" depart="603.60">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1007" type="bg_passenger" depart="604.20">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg1008" type="bg_passenger" depart="604.80">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1009" type="bg_passenger" depart="605.40">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg1010" type="bg_passenger" depart="606.00">
        <route edges="D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1011" type="bg_passenger" depart="606.60">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1012" type="bg_passenger" depart="607.20">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1013" type="bg_passenger" depart="607.80">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg1014" type="bg_passenger" depart="608.40">
        <route edges="B4B3 B3B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1015" type="bg_passenger" depart="609.00">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1016" type="bg_passenger" depart="609.60">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1017" type="bg_passenger" depart="610.20">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1018" type="bg_passenger" depart="610.80">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1019" type="bg_passenger" depart="611.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1020" type="bg_passenger" depart="612.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg1021" type="bg_passenger" depart="612.60">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1022" type="bg_passenger" depart="613.20">
        <route edges="C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1023" type="bg_passenger" depart="613.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1024" type="bg_passenger" depart="614.40">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1025" type="bg_passenger" depart="615.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg1026" type="bg_passenger" depart="615.60">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1027" type="bg_passenger" depart="616.20">
        <route edges="C3B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1028" type="bg_passenger" depart="616.80">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1029" type="bg_passenger" depart="617.40">
        <route edges="F4E4 E4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1030" type="bg_passenger" depart="618.00">
        <route edges="G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1031" type="bg_passenger" depart="618.60">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg1032" type="bg_passenger" depart="619.20">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1033" type="bg_passenger" depart="619.80">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1034" type="bg_passenger" depart="620.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1035" type="bg_passenger" depart="621.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1036" type="bg_passenger" depart="621.60">
        <route edges="G2F2 F2E2 E2D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1037" type="bg_passenger" depart="622.20">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1038" type="bg_passenger" depart="622.80">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1039" type="bg_passenger" depart="623.40">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg1040" type="bg_passenger" depart="624.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1041" type="bg_passenger" depart="624.60">
        <route edges="B4C4 C4D4 D4E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1042" type="bg_passenger" depart="625.20">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1043" type="bg_passenger" depart="625.80">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1044" type="bg_passenger" depart="626.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1045" type="bg_passenger" depart="627.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1046" type="bg_passenger" depart="627.60">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1047" type="bg_passenger" depart="628.20">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1048" type="bg_passenger" depart="628.80">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg1049" type="bg_passenger" depart="629.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1050" type="bg_passenger" depart="630.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1051" type="bg_passenger" depart="630.60">
        <route edges="G6F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1052" type="bg_passenger" depart="631.20">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1053" type="bg_passenger" depart="631.80">
        <route edges="F1F0 F0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1054" type="bg_passenger" depart="632.40">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1055" type="bg_passenger" depart="633.00">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1056" type="bg_passenger" depart="633.60">
        <route edges="G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1057" type="bg_passenger" depart="634.20">
        <route edges="D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1058" type="bg_passenger" depart="634.80">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1059" type="bg_passenger" depart="635.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1060" type="bg_passenger" depart="636.00">
        <route edges="A4A3 A3B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1061" type="bg_passenger" depart="636.60">
        <route edges="D4D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1062" type="bg_passenger" depart="637.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1063" type="bg_passenger" depart="637.80">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1064" type="bg_passenger" depart="638.40">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1065" type="bg_passenger" depart="639.00">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1066" type="bg_passenger" depart="639.60">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1067" type="bg_passenger" depart="640.20">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1068" type="bg_passenger" depart="640.80">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1069" type="bg_passenger" depart="641.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg1070" type="bg_passenger" depart="642.00">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1071" type="bg_passenger" depart="642.60">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1072" type="bg_passenger" depart="643.20">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1073" type="bg_passenger" depart="643.80">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg1074" type="bg_passenger" depart="644.40">
        <route edges="D2C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg1075" type="bg_passenger" depart="645.00">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg1076" type="bg_passenger" depart="645.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1077" type="bg_passenger" depart="646.20">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1078" type="bg_passenger" depart="646.80">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg1079" type="bg_passenger" depart="647.40">
        <route edges="C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1080" type="bg_passenger" depart="648.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1081" type="bg_passenger" depart="648.60">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1082" type="bg_passenger" depart="649.20">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg1083" type="bg_passenger" depart="649.80">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1084" type="bg_passenger" depart="650.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2"/>
    </vehicle>
    <vehicle id="bg1085" type="bg_passenger" depart="651.00">
        <route edges="B5A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1086" type="bg_passenger" depart="651.60">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg1087" type="bg_passenger" depart="652.20">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1088" type="bg_passenger" depart="652.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg1089" type="bg_passenger" depart="653.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1090" type="bg_passenger" depart="654.00">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1091" type="bg_passenger" depart="654.60">
        <route edges="F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1092" type="bg_passenger" depart="655.20">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg1093" type="bg_passenger" depart="655.80">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1094" type="bg_passenger" depart="656.40">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1095" type="bg_passenger" depart="657.00">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1096" type="bg_passenger" depart="657.60">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1097" type="bg_passenger" depart="658.20">
        <route edges="B5C5 C5D5 D5E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1098" type="bg_passenger" depart="658.80">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1099" type="bg_passenger" depart="659.40">
        <route edges="E4E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1100" type="bg_passenger" depart="660.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1101" type="bg_passenger" depart="660.60">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1102" type="bg_passenger" depart="661.20">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1103" type="bg_passenger" depart="661.80">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1104" type="bg_passenger" depart="662.40">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1105" type="bg_passenger" depart="663.00">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1106" type="bg_passenger" depart="663.60">
        <route edges="F1E1 E1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg1107" type="bg_passenger" depart="664.20">
        <route edges="F2G2 G2G3 G3G4 G4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1108" type="bg_passenger" depart="664.80">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1109" type="bg_passenger" depart="665.40">
        <route edges="E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1110" type="bg_passenger" depart="666.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1111" type="bg_passenger" depart="666.60">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1112" type="bg_passenger" depart="667.20">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1113" type="bg_passenger" depart="667.80">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1114" type="bg_passenger" depart="668.40">
        <route edges="C4D4 D4E4 E4F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1115" type="bg_passenger" depart="669.00">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1116" type="bg_passenger" depart="669.60">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg1117" type="bg_passenger" depart="670.20">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1118" type="bg_passenger" depart="670.80">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1119" type="bg_passenger" depart="671.40">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1120" type="bg_passenger" depart="672.00">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1121" type="bg_passenger" depart="672.60">
        <route edges="F2E2 E2D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1122" type="bg_passenger" depart="673.20">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1123" type="bg_passenger" depart="673.80">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1124" type="bg_passenger" depart="674.40">
        <route edges="G3F3 F3E3 E3D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1125" type="bg_passenger" depart="675.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1126" type="bg_passenger" depart="675.60">
        <route edges="C3B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1127" type="bg_passenger" depart="676.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1128" type="bg_passenger" depart="676.80">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1129" type="bg_passenger" depart="677.40">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1130" type="bg_passenger" depart="678.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1131" type="bg_passenger" depart="678.60">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1132" type="bg_passenger" depart="679.20">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1133" type="bg_passenger" depart="679.80">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1134" type="bg_passenger" depart="680.40">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1135" type="bg_passenger" depart="681.00">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1136" type="bg_passenger" depart="681.60">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1137" type="bg_passenger" depart="682.20">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1138" type="bg_passenger" depart="682.80">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1139" type="bg_passenger" depart="683.40">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1140" type="bg_passenger" depart="684.00">
        <route edges="D6D5 D5D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg1141" type="bg_passenger" depart="684.60">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1142" type="bg_passenger" depart="685.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1143" type="bg_passenger" depart="685.80">
        <route edges="D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg1144" type="bg_passenger" depart="686.40">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1145" type="bg_passenger" depart="687.00">
        <route edges="E5D5 D5C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1146" type="bg_passenger" depart="687.60">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1147" type="bg_passenger" depart="688.20">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1148" type="bg_passenger" depart="688.80">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1149" type="bg_passenger" depart="689.40">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1150" type="bg_passenger" depart="690.00">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1151" type="bg_passenger" depart="690.60">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1152" type="bg_passenger" depart="691.20">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1153" type="bg_passenger" depart="691.80">
        <route edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1154" type="bg_passenger" depart="692.40">
        <route edges="E4E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1155" type="bg_passenger" depart="693.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1156" type="bg_passenger" depart="693.60">
        <route edges="F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1157" type="bg_passenger" depart="694.20">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1158" type="bg_passenger" depart="694.80">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1159" type="bg_passenger" depart="695.40">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1160" type="bg_passenger" depart="696.00">
        <route edges="F4F3 F3F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1161" type="bg_passenger" depart="696.60">
        <route edges="G5G6 G6F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1162" type="bg_passenger" depart="697.20">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1163" type="bg_passenger" depart="697.80">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1164" type="bg_passenger" depart="698.40">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg1165" type="bg_passenger" depart="699.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1166" type="bg_passenger" depart="699.60">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1167" type="bg_passenger" depart="700.20">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1168" type="bg_passenger" depart="700.80">
        <route edges="E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg1169" type="bg_passenger" depart="701.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg1170" type="bg_passenger" depart="702.00">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1171" type="bg_passenger" depart="702.60">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1172" type="bg_passenger" depart="703.20">
        <route edges="B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg1173" type="bg_passenger" depart="703.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1174" type="bg_passenger" depart="704.40">
        <route edges="C1C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg1175" type="bg_passenger" depart="705.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1176" type="bg_passenger" depart="705.60">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1177" type="bg_passenger" depart="706.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg1178" type="bg_passenger" depart="706.80">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1179" type="bg_passenger" depart="707.40">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1180" type="bg_passenger" depart="708.00">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg1181" type="bg_passenger" depart="708.60">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1182" type="bg_passenger" depart="709.20">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg1183" type="bg_passenger" depart="709.80">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1184" type="bg_passenger" depart="710.40">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg1185" type="bg_passenger" depart="711.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1186" type="bg_passenger" depart="711.60">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1187" type="bg_passenger" depart="712.20">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1188" type="bg_passenger" depart="712.80">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1189" type="bg_passenger" depart="713.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1190" type="bg_passenger" depart="714.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1191" type="bg_passenger" depart="714.60">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg1192" type="bg_passenger" depart="715.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1193" type="bg_passenger" depart="715.80">
        <route edges="E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1194" type="bg_passenger" depart="716.40">
        <route edges="D4D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1195" type="bg_passenger" depart="717.00">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1196" type="bg_passenger" depart="717.60">
        <route edges="C2D2 D2E2 E2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1197" type="bg_passenger" depart="718.20">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg1198" type="bg_passenger" depart="718.80">
        <route edges="D4D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1199" type="bg_passenger" depart="719.40">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg1200" type="bg_passenger" depart="720.00">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1201" type="bg_passenger" depart="720.60">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg1202" type="bg_passenger" depart="721.20">
        <route edges="F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1203" type="bg_passenger" depart="721.80">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1204" type="bg_passenger" depart="722.40">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1205" type="bg_passenger" depart="723.00">
        <route edges="D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1206" type="bg_passenger" depart="723.60">
        <route edges="C4C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1207" type="bg_passenger" depart="724.20">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1208" type="bg_passenger" depart="724.80">
        <route edges="D4E4 E4E5 E5E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1209" type="bg_passenger" depart="725.40">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1210" type="bg_passenger" depart="726.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1211" type="bg_passenger" depart="726.60">
        <route edges="E5E4 E4D4 D4C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg1212" type="bg_passenger" depart="727.20">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg1213" type="bg_passenger" depart="727.80">
        <route edges="D5C5 C5B5 B5A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1214" type="bg_passenger" depart="728.40">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1215" type="bg_passenger" depart="729.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1216" type="bg_passenger" depart="729.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1217" type="bg_passenger" depart="730.20">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg1218" type="bg_passenger" depart="730.80">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1219" type="bg_passenger" depart="731.40">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1220" type="bg_passenger" depart="732.00">
        <route edges="F2G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1221" type="bg_passenger" depart="732.60">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1222" type="bg_passenger" depart="733.20">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1223" type="bg_passenger" depart="733.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5D5"/>
    </vehicle>
    <vehicle id="bg1224" type="bg_passenger" depart="734.40">
        <route edges="C6C5 C5C4 C4C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1225" type="bg_passenger" depart="735.00">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1226" type="bg_passenger" depart="735.60">
        <route edges="C5C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1227" type="bg_passenger" depart="736.20">
        <route edges="B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1228" type="bg_passenger" depart="736.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1229" type="bg_passenger" depart="737.40">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1230" type="bg_passenger" depart="738.00">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1231" type="bg_passenger" depart="738.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1232" type="bg_passenger" depart="739.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1233" type="bg_passenger" depart="739.80">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1234" type="bg_passenger" depart="740.40">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg1235" type="bg_passenger" depart="741.00">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1236" type="bg_passenger" depart="741.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1237" type="bg_passenger" depart="742.20">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1238" type="bg_passenger" depart="742.80">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1239" type="bg_passenger" depart="743.40">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1240" type="bg_passenger" depart="744.00">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1241" type="bg_passenger" depart="744.60">
        <route edges="G4F4 F4E4 E4E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg1242" type="bg_passenger" depart="745.20">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1243" type="bg_passenger" depart="745.80">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1244" type="bg_passenger" depart="746.40">
        <route edges="A4B4 B4C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1245" type="bg_passenger" depart="747.00">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1246" type="bg_passenger" depart="747.60">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1247" type="bg_passenger" depart="748.20">
        <route edges="F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1248" type="bg_passenger" depart="748.80">
        <route edges="C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1249" type="bg_passenger" depart="749.40">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1250" type="bg_passenger" depart="750.00">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1251" type="bg_passenger" depart="750.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1252" type="bg_passenger" depart="751.20">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1253" type="bg_passenger" depart="751.80">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1254" type="bg_passenger" depart="752.40">
        <route edges="B6B5 B5B4 B4B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1255" type="bg_passenger" depart="753.00">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1256" type="bg_passenger" depart="753.60">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1257" type="bg_passenger" depart="754.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg1258" type="bg_passenger" depart="754.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1259" type="bg_passenger" depart="755.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg1260" type="bg_passenger" depart="756.00">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1261" type="bg_passenger" depart="756.60">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1262" type="bg_passenger" depart="757.20">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1263" type="bg_passenger" depart="757.80">
        <route edges="E4E3 E3E2 E2E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg1264" type="bg_passenger" depart="758.40">
        <route edges="C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1265" type="bg_passenger" depart="759.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1266" type="bg_passenger" depart="759.60">
        <route edges="E3D3 D3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1267" type="bg_passenger" depart="760.20">
        <route edges="B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1268" type="bg_passenger" depart="760.80">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1269" type="bg_passenger" depart="761.40">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg1270" type="bg_passenger" depart="762.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1E1"/>
    </vehicle>
    <vehicle id="bg1271" type="bg_passenger" depart="762.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1272" type="bg_passenger" depart="763.20">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1273" type="bg_passenger" depart="763.80">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1274" type="bg_passenger" depart="764.40">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1275" type="bg_passenger" depart="765.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg1276" type="bg_passenger" depart="765.60">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1277" type="bg_passenger" depart="766.20">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1278" type="bg_passenger" depart="766.80">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg1279" type="bg_passenger" depart="767.40">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg1280" type="bg_passenger" depart="768.00">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1281" type="bg_passenger" depart="768.60">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg1282" type="bg_passenger" depart="769.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1283" type="bg_passenger" depart="769.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1284" type="bg_passenger" depart="770.40">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1285" type="bg_passenger" depart="771.00">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1286" type="bg_passenger" depart="771.60">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1287" type="bg_passenger" depart="772.20">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg1288" type="bg_passenger" depart="772.80">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1289" type="bg_passenger" depart="773.40">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1290" type="bg_passenger" depart="774.00">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1291" type="bg_passenger" depart="774.60">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1292" type="bg_passenger" depart="775.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1293" type="bg_passenger" depart="775.80">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1294" type="bg_passenger" depart="776.40">
        <route edges="E4D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1295" type="bg_passenger" depart="777.00">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1296" type="bg_passenger" depart="777.60">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1297" type="bg_passenger" depart="778.20">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1298" type="bg_passenger" depart="778.80">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1299" type="bg_passenger" depart="779.40">
        <route edges="C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1300" type="bg_passenger" depart="780.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1301" type="bg_passenger" depart="780.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1302" type="bg_passenger" depart="781.20">
        <route edges="D4C4 C4C5 C5C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg1303" type="bg_passenger" depart="781.80">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1304" type="bg_passenger" depart="782.40">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1305" type="bg_passenger" depart="783.00">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1306" type="bg_passenger" depart="783.60">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1307" type="bg_passenger" depart="784.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1308" type="bg_passenger" depart="784.80">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1309" type="bg_passenger" depart="785.40">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1310" type="bg_passenger" depart="786.00">
        <route edges="E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1311" type="bg_passenger" depart="786.60">
        <route edges="D5D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1312" type="bg_passenger" depart="787.20">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1313" type="bg_passenger" depart="787.80">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1314" type="bg_passenger" depart="788.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1315" type="bg_passenger" depart="789.00">
        <route edges="E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1316" type="bg_passenger" depart="789.60">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1317" type="bg_passenger" depart="790.20">
        <route edges="D5D4 D4D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1318" type="bg_passenger" depart="790.80">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1319" type="bg_passenger" depart="791.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1320" type="bg_passenger" depart="792.00">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1321" type="bg_passenger" depart="792.60">
        <route edges="B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1322" type="bg_passenger" depart="793.20">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg1323" type="bg_passenger" depart="793.80">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1324" type="bg_passenger" depart="794.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1325" type="bg_passenger" depart="795.00">
        <route edges="F3G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1326" type="bg_passenger" depart="795.60">
        <route edges="D3D2 D2E2 E2F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1327" type="bg_passenger" depart="796.20">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1328" type="bg_passenger" depart="796.80">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1329" type="bg_passenger" depart="797.40">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1330" type="bg_passenger" depart="798.00">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1331" type="bg_passenger" depart="798.60">
        <route edges="F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1332" type="bg_passenger" depart="799.20">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1333" type="bg_passenger" depart="799.80">
        <route edges="B5B6 B6C6 C6C5 C5C4 C4C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1334" type="bg_passenger" depart="800.40">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg1335" type="bg_passenger" depart="801.00">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1336" type="bg_passenger" depart="801.60">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1337" type="bg_passenger" depart="802.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1338" type="bg_passenger" depart="802.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1339" type="bg_passenger" depart="803.40">
        <route edges="A5A4 A4B4 B4C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1340" type="bg_passenger" depart="804.00">
        <route edges="B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1341" type="bg_passenger" depart="804.60">
        <route edges="F1F2 F2E2 E2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1342" type="bg_passenger" depart="805.20">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1343" type="bg_passenger" depart="805.80">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1344" type="bg_passenger" depart="806.40">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1345" type="bg_passenger" depart="807.00">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg1346" type="bg_passenger" depart="807.60">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1347" type="bg_passenger" depart="808.20">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1348" type="bg_passenger" depart="808.80">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1349" type="bg_passenger" depart="809.40">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg1350" type="bg_passenger" depart="810.00">
        <route edges="D0D1 D1D2 D2D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1351" type="bg_passenger" depart="810.60">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1352" type="bg_passenger" depart="811.20">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1353" type="bg_passenger" depart="811.80">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1354" type="bg_passenger" depart="812.40">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1355" type="bg_passenger" depart="813.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1356" type="bg_passenger" depart="813.60">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1357" type="bg_passenger" depart="814.20">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1358" type="bg_passenger" depart="814.80">
        <route edges="E4E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1359" type="bg_passenger" depart="815.40">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1360" type="bg_passenger" depart="816.00">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1361" type="bg_passenger" depart="816.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1362" type="bg_passenger" depart="817.20">
        <route edges="G3G4 G4F4 F4E4 E4E3 E3E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1363" type="bg_passenger" depart="817.80">
        <route edges="F0F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1364" type="bg_passenger" depart="818.40">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1365" type="bg_passenger" depart="819.00">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1366" type="bg_passenger" depart="819.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1367" type="bg_passenger" depart="820.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1368" type="bg_passenger" depart="820.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1369" type="bg_passenger" depart="821.40">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1370" type="bg_passenger" depart="822.00">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1371" type="bg_passenger" depart="822.60">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg1372" type="bg_passenger" depart="823.20">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg1373" type="bg_passenger" depart="823.80">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1374" type="bg_passenger" depart="824.40">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1375" type="bg_passenger" depart="825.00">
        <route edges="E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1376" type="bg_passenger" depart="825.60">
        <route edges="E3D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg1377" type="bg_passenger" depart="826.20">
        <route edges="F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1378" type="bg_passenger" depart="826.80">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg1379" type="bg_passenger" depart="827.40">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1380" type="bg_passenger" depart="828.00">
        <route edges="B5B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1381" type="bg_passenger" depart="828.60">
        <route edges="E3E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1382" type="bg_passenger" depart="829.20">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1383" type="bg_passenger" depart="829.80">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1384" type="bg_passenger" depart="830.40">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1385" type="bg_passenger" depart="831.00">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1386" type="bg_passenger" depart="831.60">
        <route edges="F2F3 F3E3 E3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1387" type="bg_passenger" depart="832.20">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1388" type="bg_passenger" depart="832.80">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1389" type="bg_passenger" depart="833.40">
        <route edges="B2C2 C2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg1390" type="bg_passenger" depart="834.00">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1391" type="bg_passenger" depart="834.60">
        <route edges="D3D2 D2E2 E2F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1392" type="bg_passenger" depart="835.20">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1393" type="bg_passenger" depart="835.80">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1394" type="bg_passenger" depart="836.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1395" type="bg_passenger" depart="837.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1396" type="bg_passenger" depart="837.60">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1397" type="bg_passenger" depart="838.20">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1398" type="bg_passenger" depart="838.80">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1399" type="bg_passenger" depart="839.40">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1400" type="bg_passenger" depart="840.00">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1401" type="bg_passenger" depart="840.60">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1402" type="bg_passenger" depart="841.20">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg1403" type="bg_passenger" depart="841.80">
        <route edges="D5D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1404" type="bg_passenger" depart="842.40">
        <route edges="C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1405" type="bg_passenger" depart="843.00">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1406" type="bg_passenger" depart="843.60">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1407" type="bg_passenger" depart="844.20">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg1408" type="bg_passenger" depart="844.80">
        <route edges="E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1409" type="bg_passenger" depart="845.40">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg1410" type="bg_passenger" depart="846.00">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1411" type="bg_passenger" depart="846.60">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1412" type="bg_passenger" depart="847.20">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1413" type="bg_passenger" depart="847.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1414" type="bg_passenger" depart="848.40">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg1415" type="bg_passenger" depart="849.00">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg1416" type="bg_passenger" depart="849.60">
        <route edges="C3D3 D3E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1417" type="bg_passenger" depart="850.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1418" type="bg_passenger" depart="850.80">
        <route edges="G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg1419" type="bg_passenger" depart="851.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1420" type="bg_passenger" depart="852.00">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1421" type="bg_passenger" depart="852.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg1422" type="bg_passenger" depart="853.20">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1423" type="bg_passenger" depart="853.80">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1424" type="bg_passenger" depart="854.40">
        <route edges="C6C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1425" type="bg_passenger" depart="855.00">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1426" type="bg_passenger" depart="855.60">
        <route edges="C3C4 C4C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1427" type="bg_passenger" depart="856.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1428" type="bg_passenger" depart="856.80">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1429" type="bg_passenger" depart="857.40">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1430" type="bg_passenger" depart="858.00">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1431" type="bg_passenger" depart="858.60">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1432" type="bg_passenger" depart="859.20">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1433" type="bg_passenger" depart="859.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1434" type="bg_passenger" depart="860.40">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1435" type="bg_passenger" depart="861.00">
        <route edges="D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1436" type="bg_passenger" depart="861.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1437" type="bg_passenger" depart="862.20">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1438" type="bg_passenger" depart="862.80">
        <route edges="D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1439" type="bg_passenger" depart="863.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1440" type="bg_passenger" depart="864.00">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1441" type="bg_passenger" depart="864.60">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1442" type="bg_passenger" depart="865.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1443" type="bg_passenger" depart="865.80">
        <route edges="A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1444" type="bg_passenger" depart="866.40">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg1445" type="bg_passenger" depart="867.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg1446" type="bg_passenger" depart="867.60">
        <route edges="A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1447" type="bg_passenger" depart="868.20">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg1448" type="bg_passenger" depart="868.80">
        <route edges="F6F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1449" type="bg_passenger" depart="869.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1450" type="bg_passenger" depart="870.00">
        <route edges="E4E5 E5E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1451" type="bg_passenger" depart="870.60">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1452" type="bg_passenger" depart="871.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1453" type="bg_passenger" depart="871.80">
        <route edges="A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1454" type="bg_passenger" depart="872.40">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1455" type="bg_passenger" depart="873.00">
        <route edges="D2D3 D3D4 D4D5 D5D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg1456" type="bg_passenger" depart="873.60">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg1457" type="bg_passenger" depart="874.20">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1458" type="bg_passenger" depart="874.80">
        <route edges="D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1459" type="bg_passenger" depart="875.40">
        <route edges="D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1460" type="bg_passenger" depart="876.00">
        <route edges="E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1461" type="bg_passenger" depart="876.60">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1462" type="bg_passenger" depart="877.20">
        <route edges="F2G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg1463" type="bg_passenger" depart="877.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1464" type="bg_passenger" depart="878.40">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1465" type="bg_passenger" depart="879.00">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1466" type="bg_passenger" depart="879.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1467" type="bg_passenger" depart="880.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1468" type="bg_passenger" depart="880.80">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1469" type="bg_passenger" depart="881.40">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1470" type="bg_passenger" depart="882.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1471" type="bg_passenger" depart="882.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1472" type="bg_passenger" depart="883.20">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1473" type="bg_passenger" depart="883.80">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg1474" type="bg_passenger" depart="884.40">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1475" type="bg_passenger" depart="885.00">
        <route edges="E5E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1476" type="bg_passenger" depart="885.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1477" type="bg_passenger" depart="886.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1478" type="bg_passenger" depart="886.80">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1479" type="bg_passenger" depart="887.40">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1480" type="bg_passenger" depart="888.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg1481" type="bg_passenger" depart="888.60">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1482" type="bg_passenger" depart="889.20">
        <route edges="D6D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg1483" type="bg_passenger" depart="889.80">
        <route edges="F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1484" type="bg_passenger" depart="890.40">
        <route edges="D3D4 D4D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1485" type="bg_passenger" depart="891.00">
        <route edges="E0E1 E1E2 E2E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg1486" type="bg_passenger" depart="891.60">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg1487" type="bg_passenger" depart="892.20">
        <route edges="F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1488" type="bg_passenger" depart="892.80">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1489" type="bg_passenger" depart="893.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1490" type="bg_passenger" depart="894.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1491" type="bg_passenger" depart="894.60">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1492" type="bg_passenger" depart="895.20">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1493" type="bg_passenger" depart="895.80">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1494" type="bg_passenger" depart="896.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg1495" type="bg_passenger" depart="897.00">
        <route edges="F1E1 E1E2 E2E3 E3E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1496" type="bg_passenger" depart="897.60">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1497" type="bg_passenger" depart="898.20">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1498" type="bg_passenger" depart="898.80">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1499" type="bg_passenger" depart="899.40">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1500" type="bg_passenger" depart="900.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1501" type="bg_passenger" depart="900.60">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1502" type="bg_passenger" depart="901.20">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1503" type="bg_passenger" depart="901.80">
        <route edges="D4D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1504" type="bg_passenger" depart="902.40">
        <route edges="E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1505" type="bg_passenger" depart="903.00">
        <route edges="C0C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1506" type="bg_passenger" depart="903.60">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1507" type="bg_passenger" depart="904.20">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1508" type="bg_passenger" depart="904.80">
        <route edges="F0E0 E0E1 E1E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1509" type="bg_passenger" depart="905.40">
        <route edges="D4E4 E4F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1510" type="bg_passenger" depart="906.00">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg1511" type="bg_passenger" depart="906.60">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1512" type="bg_passenger" depart="907.20">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1513" type="bg_passenger" depart="907.80">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1514" type="bg_passenger" depart="908.40">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1515" type="bg_passenger" depart="909.00">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1516" type="bg_passenger" depart="909.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1517" type="bg_passenger" depart="910.20">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg1518" type="bg_passenger" depart="910.80">
        <route edges="D4E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1519" type="bg_passenger" depart="911.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1520" type="bg_passenger" depart="912.00">
        <route edges="B1B2 B2B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1521" type="bg_passenger" depart="912.60">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1522" type="bg_passenger" depart="913.20">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1523" type="bg_passenger" depart="913.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1524" type="bg_passenger" depart="914.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1525" type="bg_passenger" depart="915.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg1526" type="bg_passenger" depart="915.60">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1527" type="bg_passenger" depart="916.20">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1528" type="bg_passenger" depart="916.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1529" type="bg_passenger" depart="917.40">
        <route edges="C3D3 D3E3 E3F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg1530" type="bg_passenger" depart="918.00">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1531" type="bg_passenger" depart="918.60">
        <route edges="D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1532" type="bg_passenger" depart="919.20">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1533" type="bg_passenger" depart="919.80">
        <route edges="D5C5 C5B5 B5B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1534" type="bg_passenger" depart="920.40">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1535" type="bg_passenger" depart="921.00">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1536" type="bg_passenger" depart="921.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1537" type="bg_passenger" depart="922.20">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1538" type="bg_passenger" depart="922.80">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1539" type="bg_passenger" depart="923.40">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg1540" type="bg_passenger" depart="924.00">
        <route edges="D5D4 D4D3 D3D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1541" type="bg_passenger" depart="924.60">
        <route edges="B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg1542" type="bg_passenger" depart="925.20">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1543" type="bg_passenger" depart="925.80">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg1544" type="bg_passenger" depart="926.40">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg1545" type="bg_passenger" depart="927.00">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1546" type="bg_passenger" depart="927.60">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1547" type="bg_passenger" depart="928.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1548" type="bg_passenger" depart="928.80">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1549" type="bg_passenger" depart="929.40">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1550" type="bg_passenger" depart="930.00">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg1551" type="bg_passenger" depart="930.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1552" type="bg_passenger" depart="931.20">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1553" type="bg_passenger" depart="931.80">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1554" type="bg_passenger" depart="932.40">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1555" type="bg_passenger" depart="933.00">
        <route edges="C3D3 D3E3 E3F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg1556" type="bg_passenger" depart="933.60">
        <route edges="F0F1 F1F2 F2E2 E2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1557" type="bg_passenger" depart="934.20">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1558" type="bg_passenger" depart="934.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg1559" type="bg_passenger" depart="935.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1560" type="bg_passenger" depart="936.00">
        <route edges="F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1561" type="bg_passenger" depart="936.60">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1562" type="bg_passenger" depart="937.20">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg1563" type="bg_passenger" depart="937.80">
        <route edges="E5D5 D5D4 D4D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1564" type="bg_passenger" depart="938.40">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1565" type="bg_passenger" depart="939.00">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1566" type="bg_passenger" depart="939.60">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1567" type="bg_passenger" depart="940.20">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1568" type="bg_passenger" depart="940.80">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1569" type="bg_passenger" depart="941.40">
        <route edges="D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1570" type="bg_passenger" depart="942.00">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1571" type="bg_passenger" depart="942.60">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg1572" type="bg_passenger" depart="943.20">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1573" type="bg_passenger" depart="943.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1574" type="bg_passenger" depart="944.40">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1575" type="bg_passenger" depart="945.00">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1576" type="bg_passenger" depart="945.60">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1577" type="bg_passenger" depart="946.20">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1578" type="bg_passenger" depart="946.80">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg1579" type="bg_passenger" depart="947.40">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1580" type="bg_passenger" depart="948.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1581" type="bg_passenger" depart="948.60">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg1582" type="bg_passenger" depart="949.20">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg1583" type="bg_passenger" depart="949.80">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1584" type="bg_passenger" depart="950.40">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1585" type="bg_passenger" depart="951.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1586" type="bg_passenger" depart="951.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1587" type="bg_passenger" depart="952.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1588" type="bg_passenger" depart="952.80">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1589" type="bg_passenger" depart="953.40">
        <route edges="F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1590" type="bg_passenger" depart="954.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1591" type="bg_passenger" depart="954.60">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1592" type="bg_passenger" depart="955.20">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1593" type="bg_passenger" depart="955.80">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1594" type="bg_passenger" depart="956.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1595" type="bg_passenger" depart="957.00">
        <route edges="B2B3 B3B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg1596" type="bg_passenger" depart="957.60">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1597" type="bg_passenger" depart="958.20">
        <route edges="G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1598" type="bg_passenger" depart="958.80">
        <route edges="B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1599" type="bg_passenger" depart="959.40">
        <route edges="B4C4 C4D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg1600" type="bg_passenger" depart="960.00">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1601" type="bg_passenger" depart="960.60">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1602" type="bg_passenger" depart="961.20">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1603" type="bg_passenger" depart="961.80">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1604" type="bg_passenger" depart="962.40">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1605" type="bg_passenger" depart="963.00">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1606" type="bg_passenger" depart="963.60">
        <route edges="D4E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1607" type="bg_passenger" depart="964.20">
        <route edges="D5D4 D4D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1608" type="bg_passenger" depart="964.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1609" type="bg_passenger" depart="965.40">
        <route edges="F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1610" type="bg_passenger" depart="966.00">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1611" type="bg_passenger" depart="966.60">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg1612" type="bg_passenger" depart="967.20">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg1613" type="bg_passenger" depart="967.80">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1614" type="bg_passenger" depart="968.40">
        <route edges="B3C3 C3D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg1615" type="bg_passenger" depart="969.00">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1616" type="bg_passenger" depart="969.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1617" type="bg_passenger" depart="970.20">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1618" type="bg_passenger" depart="970.80">
        <route edges="D3E3 E3F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1619" type="bg_passenger" depart="971.40">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1620" type="bg_passenger" depart="972.00">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1621" type="bg_passenger" depart="972.60">
        <route edges="B4B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1622" type="bg_passenger" depart="973.20">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg1623" type="bg_passenger" depart="973.80">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1624" type="bg_passenger" depart="974.40">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1625" type="bg_passenger" depart="975.00">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1626" type="bg_passenger" depart="975.60">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1627" type="bg_passenger" depart="976.20">
        <route edges="D2E2 E2F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1628" type="bg_passenger" depart="976.80">
        <route edges="G6G5 G5G4 G4F4 F4F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1629" type="bg_passenger" depart="977.40">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1630" type="bg_passenger" depart="978.00">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1631" type="bg_passenger" depart="978.60">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg1632" type="bg_passenger" depart="979.20">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1633" type="bg_passenger" depart="979.80">
        <route edges="G3F3 F3E3 E3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1634" type="bg_passenger" depart="980.40">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1635" type="bg_passenger" depart="981.00">
        <route edges="G2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1636" type="bg_passenger" depart="981.60">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4"/>
    </vehicle>
    <vehicle id="bg1637" type="bg_passenger" depart="982.20">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1638" type="bg_passenger" depart="982.80">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1639" type="bg_passenger" depart="983.40">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1640" type="bg_passenger" depart="984.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1641" type="bg_passenger" depart="984.60">
        <route edges="D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1642" type="bg_passenger" depart="985.20">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1643" type="bg_passenger" depart="985.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg1644" type="bg_passenger" depart="986.40">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1645" type="bg_passenger" depart="987.00">
        <route edges="D5D4 D4D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1646" type="bg_passenger" depart="987.60">
        <route edges="F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1647" type="bg_passenger" depart="988.20">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1648" type="bg_passenger" depart="988.80">
        <route edges="G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1649" type="bg_passenger" depart="989.40">
        <route edges="F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1650" type="bg_passenger" depart="990.00">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg1651" type="bg_passenger" depart="990.60">
        <route edges="A4A3 A3B3 B3C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1652" type="bg_passenger" depart="991.20">
        <route edges="E5E6 E6D6 D6C6 C6C5 C5C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg1653" type="bg_passenger" depart="991.80">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg1654" type="bg_passenger" depart="992.40">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1655" type="bg_passenger" depart="993.00">
        <route edges="C2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1656" type="bg_passenger" depart="993.60">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1657" type="bg_passenger" depart="994.20">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg1658" type="bg_passenger" depart="994.80">
        <route edges="E2E3 E3E4 E4E5 E5E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1659" type="bg_passenger" depart="995.40">
        <route edges="B3B4 B4B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg1660" type="bg_passenger" depart="996.00">
        <route edges="F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1661" type="bg_passenger" depart="996.60">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg1662" type="bg_passenger" depart="997.20">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg1663" type="bg_passenger" depart="997.80">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1664" type="bg_passenger" depart="998.40">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1665" type="bg_passenger" depart="999.00">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg1666" type="bg_passenger" depart="999.60">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1667" type="bg_passenger" depart="1000.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1668" type="bg_passenger" depart="1000.80">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1669" type="bg_passenger" depart="1001.40">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1670" type="bg_passenger" depart="1002.00">
        <route edges="A5B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1671" type="bg_passenger" depart="1002.60">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1672" type="bg_passenger" depart="1003.20">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4D4 D4C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1673" type="bg_passenger" depart="1003.80">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1674" type="bg_passenger" depart="1004.40">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1675" type="bg_passenger" depart="1005.00">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1676" type="bg_passenger" depart="1005.60">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1677" type="bg_passenger" depart="1006.20">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1678" type="bg_passenger" depart="1006.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1679" type="bg_passenger" depart="1007.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1680" type="bg_passenger" depart="1008.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1681" type="bg_passenger" depart="1008.60">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1682" type="bg_passenger" depart="1009.20">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1683" type="bg_passenger" depart="1009.80">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1684" type="bg_passenger" depart="1010.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1685" type="bg_passenger" depart="1011.00">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1686" type="bg_passenger" depart="1011.60">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1687" type="bg_passenger" depart="1012.20">
        <route edges="F3E3 E3D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1688" type="bg_passenger" depart="1012.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1689" type="bg_passenger" depart="1013.40">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1690" type="bg_passenger" depart="1014.00">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1691" type="bg_passenger" depart="1014.60">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1692" type="bg_passenger" depart="1015.20">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1693" type="bg_passenger" depart="1015.80">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1694" type="bg_passenger" depart="1016.40">
        <route edges="E2D2 D2D3 D3D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg1695" type="bg_passenger" depart="1017.00">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1696" type="bg_passenger" depart="1017.60">
        <route edges="D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg1697" type="bg_passenger" depart="1018.20">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1698" type="bg_passenger" depart="1018.80">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1699" type="bg_passenger" depart="1019.40">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1700" type="bg_passenger" depart="1020.00">
        <route edges="D4D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1701" type="bg_passenger" depart="1020.60">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1702" type="bg_passenger" depart="1021.20">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1703" type="bg_passenger" depart="1021.80">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1704" type="bg_passenger" depart="1022.40">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1705" type="bg_passenger" depart="1023.00">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1706" type="bg_passenger" depart="1023.60">
        <route edges="F4G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1707" type="bg_passenger" depart="1024.20">
        <route edges="F0E0 E0E1 E1E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1708" type="bg_passenger" depart="1024.80">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1709" type="bg_passenger" depart="1025.40">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1710" type="bg_passenger" depart="1026.00">
        <route edges="D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg1711" type="bg_passenger" depart="1026.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1712" type="bg_passenger" depart="1027.20">
        <route edges="D1D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg1713" type="bg_passenger" depart="1027.80">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1714" type="bg_passenger" depart="1028.40">
        <route edges="B4C4 C4D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg1715" type="bg_passenger" depart="1029.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1716" type="bg_passenger" depart="1029.60">
        <route edges="G3F3 F3E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1717" type="bg_passenger" depart="1030.20">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1718" type="bg_passenger" depart="1030.80">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1719" type="bg_passenger" depart="1031.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1720" type="bg_passenger" depart="1032.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg1721" type="bg_passenger" depart="1032.60">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg1722" type="bg_passenger" depart="1033.20">
        <route edges="F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1723" type="bg_passenger" depart="1033.80">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg1724" type="bg_passenger" depart="1034.40">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1725" type="bg_passenger" depart="1035.00">
        <route edges="F5E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1726" type="bg_passenger" depart="1035.60">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1727" type="bg_passenger" depart="1036.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1728" type="bg_passenger" depart="1036.80">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1729" type="bg_passenger" depart="1037.40">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1730" type="bg_passenger" depart="1038.00">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1731" type="bg_passenger" depart="1038.60">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1732" type="bg_passenger" depart="1039.20">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1733" type="bg_passenger" depart="1039.80">
        <route edges="E6E5 E5E4 E4E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1734" type="bg_passenger" depart="1040.40">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1735" type="bg_passenger" depart="1041.00">
        <route edges="C6C5 C5C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1736" type="bg_passenger" depart="1041.60">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1737" type="bg_passenger" depart="1042.20">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1738" type="bg_passenger" depart="1042.80">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1739" type="bg_passenger" depart="1043.40">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1740" type="bg_passenger" depart="1044.00">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1741" type="bg_passenger" depart="1044.60">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg1742" type="bg_passenger" depart="1045.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1743" type="bg_passenger" depart="1045.80">
        <route edges="F1F2 F2F3 F3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1744" type="bg_passenger" depart="1046.40">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1745" type="bg_passenger" depart="1047.00">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1746" type="bg_passenger" depart="1047.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1747" type="bg_passenger" depart="1048.20">
        <route edges="C5C4 C4D4 D4E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1748" type="bg_passenger" depart="1048.80">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1749" type="bg_passenger" depart="1049.40">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1750" type="bg_passenger" depart="1050.00">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1751" type="bg_passenger" depart="1050.60">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1752" type="bg_passenger" depart="1051.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1753" type="bg_passenger" depart="1051.80">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1754" type="bg_passenger" depart="1052.40">
        <route edges="D1D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg1755" type="bg_passenger" depart="1053.00">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1756" type="bg_passenger" depart="1053.60">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1757" type="bg_passenger" depart="1054.20">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1758" type="bg_passenger" depart="1054.80">
        <route edges="D2D3 D3D4 D4D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1759" type="bg_passenger" depart="1055.40">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1760" type="bg_passenger" depart="1056.00">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1761" type="bg_passenger" depart="1056.60">
        <route edges="D4C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg1762" type="bg_passenger" depart="1057.20">
        <route edges="D3C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg1763" type="bg_passenger" depart="1057.80">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg1764" type="bg_passenger" depart="1058.40">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1765" type="bg_passenger" depart="1059.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1766" type="bg_passenger" depart="1059.60">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg1767" type="bg_passenger" depart="1060.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1768" type="bg_passenger" depart="1060.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1769" type="bg_passenger" depart="1061.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1770" type="bg_passenger" depart="1062.00">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1771" type="bg_passenger" depart="1062.60">
        <route edges="E0F0 F0G0 G0G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1772" type="bg_passenger" depart="1063.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg1773" type="bg_passenger" depart="1063.80">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1774" type="bg_passenger" depart="1064.40">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1775" type="bg_passenger" depart="1065.00">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1776" type="bg_passenger" depart="1065.60">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg1777" type="bg_passenger" depart="1066.20">
        <route edges="D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1778" type="bg_passenger" depart="1066.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1779" type="bg_passenger" depart="1067.40">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg1780" type="bg_passenger" depart="1068.00">
        <route edges="E4E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1781" type="bg_passenger" depart="1068.60">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg1782" type="bg_passenger" depart="1069.20">
        <route edges="G0F0 F0E0 E0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1783" type="bg_passenger" depart="1069.80">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1784" type="bg_passenger" depart="1070.40">
        <route edges="E3D3 D3C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1785" type="bg_passenger" depart="1071.00">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1786" type="bg_passenger" depart="1071.60">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1787" type="bg_passenger" depart="1072.20">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg1788" type="bg_passenger" depart="1072.80">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1789" type="bg_passenger" depart="1073.40">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1790" type="bg_passenger" depart="1074.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1791" type="bg_passenger" depart="1074.60">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1792" type="bg_passenger" depart="1075.20">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1793" type="bg_passenger" depart="1075.80">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1794" type="bg_passenger" depart="1076.40">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1795" type="bg_passenger" depart="1077.00">
        <route edges="F4F3 F3F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1796" type="bg_passenger" depart="1077.60">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1797" type="bg_passenger" depart="1078.20">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1798" type="bg_passenger" depart="1078.80">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg1799" type="bg_passenger" depart="1079.40">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1800" type="bg_passenger" depart="1080.00">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1801" type="bg_passenger" depart="1080.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1802" type="bg_passenger" depart="1081.20">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1803" type="bg_passenger" depart="1081.80">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1804" type="bg_passenger" depart="1082.40">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg1805" type="bg_passenger" depart="1083.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg1806" type="bg_passenger" depart="1083.60">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1807" type="bg_passenger" depart="1084.20">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1808" type="bg_passenger" depart="1084.80">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1809" type="bg_passenger" depart="1085.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg1810" type="bg_passenger" depart="1086.00">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1811" type="bg_passenger" depart="1086.60">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1812" type="bg_passenger" depart="1087.20">
        <route edges="F0F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1813" type="bg_passenger" depart="1087.80">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg1814" type="bg_passenger" depart="1088.40">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1815" type="bg_passenger" depart="1089.00">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1816" type="bg_passenger" depart="1089.60">
        <route edges="D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1817" type="bg_passenger" depart="1090.20">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1818" type="bg_passenger" depart="1090.80">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg1819" type="bg_passenger" depart="1091.40">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1820" type="bg_passenger" depart="1092.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1821" type="bg_passenger" depart="1092.60">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1822" type="bg_passenger" depart="1093.20">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg1823" type="bg_passenger" depart="1093.80">
        <route edges="C6C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1824" type="bg_passenger" depart="1094.40">
        <route edges="D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1825" type="bg_passenger" depart="1095.00">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1826" type="bg_passenger" depart="1095.60">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg1827" type="bg_passenger" depart="1096.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1828" type="bg_passenger" depart="1096.80">
        <route edges="D3D4 D4D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg1829" type="bg_passenger" depart="1097.40">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1830" type="bg_passenger" depart="1098.00">
        <route edges="F1F0 F0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1831" type="bg_passenger" depart="1098.60">
        <route edges="C0C1 C1C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1832" type="bg_passenger" depart="1099.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg1833" type="bg_passenger" depart="1099.80">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1834" type="bg_passenger" depart="1100.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1835" type="bg_passenger" depart="1101.00">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1836" type="bg_passenger" depart="1101.60">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1837" type="bg_passenger" depart="1102.20">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1838" type="bg_passenger" depart="1102.80">
        <route edges="C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1839" type="bg_passenger" depart="1103.40">
        <route edges="C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1840" type="bg_passenger" depart="1104.00">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg1841" type="bg_passenger" depart="1104.60">
        <route edges="G1F1 F1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1842" type="bg_passenger" depart="1105.20">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1843" type="bg_passenger" depart="1105.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1844" type="bg_passenger" depart="1106.40">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1845" type="bg_passenger" depart="1107.00">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1846" type="bg_passenger" depart="1107.60">
        <route edges="G1G2 G2F2 F2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1847" type="bg_passenger" depart="1108.20">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1848" type="bg_passenger" depart="1108.80">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg1849" type="bg_passenger" depart="1109.40">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1850" type="bg_passenger" depart="1110.00">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1851" type="bg_passenger" depart="1110.60">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1852" type="bg_passenger" depart="1111.20">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1853" type="bg_passenger" depart="1111.80">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1854" type="bg_passenger" depart="1112.40">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1855" type="bg_passenger" depart="1113.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg1856" type="bg_passenger" depart="1113.60">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1857" type="bg_passenger" depart="1114.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1858" type="bg_passenger" depart="1114.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1859" type="bg_passenger" depart="1115.40">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1860" type="bg_passenger" depart="1116.00">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1861" type="bg_passenger" depart="1116.60">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1862" type="bg_passenger" depart="1117.20">
        <route edges="A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1863" type="bg_passenger" depart="1117.80">
        <route edges="E4F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1864" type="bg_passenger" depart="1118.40">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1865" type="bg_passenger" depart="1119.00">
        <route edges="F5E5 E5D5 D5C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1866" type="bg_passenger" depart="1119.60">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1867" type="bg_passenger" depart="1120.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1868" type="bg_passenger" depart="1120.80">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1869" type="bg_passenger" depart="1121.40">
        <route edges="E3E4 E4E5 E5E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg1870" type="bg_passenger" depart="1122.00">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1871" type="bg_passenger" depart="1122.60">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg1872" type="bg_passenger" depart="1123.20">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg1873" type="bg_passenger" depart="1123.80">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1874" type="bg_passenger" depart="1124.40">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg1875" type="bg_passenger" depart="1125.00">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1876" type="bg_passenger" depart="1125.60">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg1877" type="bg_passenger" depart="1126.20">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1878" type="bg_passenger" depart="1126.80">
        <route edges="D4D5 D5C5 C5B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1879" type="bg_passenger" depart="1127.40">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5C5"/>
    </vehicle>
    <vehicle id="bg1880" type="bg_passenger" depart="1128.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg1881" type="bg_passenger" depart="1128.60">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1882" type="bg_passenger" depart="1129.20">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg1883" type="bg_passenger" depart="1129.80">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1884" type="bg_passenger" depart="1130.40">
        <route edges="B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1885" type="bg_passenger" depart="1131.00">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1886" type="bg_passenger" depart="1131.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg1887" type="bg_passenger" depart="1132.20">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1888" type="bg_passenger" depart="1132.80">
        <route edges="C4D4 D4E4 E4F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg1889" type="bg_passenger" depart="1133.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1890" type="bg_passenger" depart="1134.00">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1891" type="bg_passenger" depart="1134.60">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1892" type="bg_passenger" depart="1135.20">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1893" type="bg_passenger" depart="1135.80">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1894" type="bg_passenger" depart="1136.40">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1895" type="bg_passenger" depart="1137.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg1896" type="bg_passenger" depart="1137.60">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1897" type="bg_passenger" depart="1138.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg1898" type="bg_passenger" depart="1138.80">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1899" type="bg_passenger" depart="1139.40">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1900" type="bg_passenger" depart="1140.00">
        <route edges="A2A3 A3A4 A4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg1901" type="bg_passenger" depart="1140.60">
        <route edges="C4D4 D4E4 E4F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg1902" type="bg_passenger" depart="1141.20">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg1903" type="bg_passenger" depart="1141.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg1904" type="bg_passenger" depart="1142.40">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1905" type="bg_passenger" depart="1143.00">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1906" type="bg_passenger" depart="1143.60">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1907" type="bg_passenger" depart="1144.20">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg1908" type="bg_passenger" depart="1144.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1909" type="bg_passenger" depart="1145.40">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1910" type="bg_passenger" depart="1146.00">
        <route edges="C3C4 C4C5 C5C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1911" type="bg_passenger" depart="1146.60">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg1912" type="bg_passenger" depart="1147.20">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1913" type="bg_passenger" depart="1147.80">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1914" type="bg_passenger" depart="1148.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg1915" type="bg_passenger" depart="1149.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1916" type="bg_passenger" depart="1149.60">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1917" type="bg_passenger" depart="1150.20">
        <route edges="D1E1 E1F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg1918" type="bg_passenger" depart="1150.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg1919" type="bg_passenger" depart="1151.40">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg1920" type="bg_passenger" depart="1152.00">
        <route edges="G6G5 G5F5 F5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg1921" type="bg_passenger" depart="1152.60">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1922" type="bg_passenger" depart="1153.20">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg1923" type="bg_passenger" depart="1153.80">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1924" type="bg_passenger" depart="1154.40">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1925" type="bg_passenger" depart="1155.00">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1926" type="bg_passenger" depart="1155.60">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1927" type="bg_passenger" depart="1156.20">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1928" type="bg_passenger" depart="1156.80">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1929" type="bg_passenger" depart="1157.40">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg1930" type="bg_passenger" depart="1158.00">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1931" type="bg_passenger" depart="1158.60">
        <route edges="F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg1932" type="bg_passenger" depart="1159.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1933" type="bg_passenger" depart="1159.80">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1934" type="bg_passenger" depart="1160.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1935" type="bg_passenger" depart="1161.00">
        <route edges="F0F1 F1F2 F2E2 E2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1936" type="bg_passenger" depart="1161.60">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1937" type="bg_passenger" depart="1162.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg1938" type="bg_passenger" depart="1162.80">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1939" type="bg_passenger" depart="1163.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1940" type="bg_passenger" depart="1164.00">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1941" type="bg_passenger" depart="1164.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1942" type="bg_passenger" depart="1165.20">
        <route edges="D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1943" type="bg_passenger" depart="1165.80">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg1944" type="bg_passenger" depart="1166.40">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg1945" type="bg_passenger" depart="1167.00">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1946" type="bg_passenger" depart="1167.60">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg1947" type="bg_passenger" depart="1168.20">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1948" type="bg_passenger" depart="1168.80">
        <route edges="F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg1949" type="bg_passenger" depart="1169.40">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg1950" type="bg_passenger" depart="1170.00">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1951" type="bg_passenger" depart="1170.60">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg1952" type="bg_passenger" depart="1171.20">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg1953" type="bg_passenger" depart="1171.80">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg1954" type="bg_passenger" depart="1172.40">
        <route edges="D6D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1955" type="bg_passenger" depart="1173.00">
        <route edges="A5A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1956" type="bg_passenger" depart="1173.60">
        <route edges="A4A3 A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1957" type="bg_passenger" depart="1174.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg1958" type="bg_passenger" depart="1174.80">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1959" type="bg_passenger" depart="1175.40">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1960" type="bg_passenger" depart="1176.00">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1961" type="bg_passenger" depart="1176.60">
        <route edges="E5D5 D5C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1962" type="bg_passenger" depart="1177.20">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1963" type="bg_passenger" depart="1177.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg1964" type="bg_passenger" depart="1178.40">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1965" type="bg_passenger" depart="1179.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg1966" type="bg_passenger" depart="1179.60">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1967" type="bg_passenger" depart="1180.20">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1968" type="bg_passenger" depart="1180.80">
        <route edges="G2G1 G1F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg1969" type="bg_passenger" depart="1181.40">
        <route edges="C1C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1970" type="bg_passenger" depart="1182.00">
        <route edges="E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg1971" type="bg_passenger" depart="1182.60">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg1972" type="bg_passenger" depart="1183.20">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1973" type="bg_passenger" depart="1183.80">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg1974" type="bg_passenger" depart="1184.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1975" type="bg_passenger" depart="1185.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg1976" type="bg_passenger" depart="1185.60">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg1977" type="bg_passenger" depart="1186.20">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1978" type="bg_passenger" depart="1186.80">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1979" type="bg_passenger" depart="1187.40">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg1980" type="bg_passenger" depart="1188.00">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg1981" type="bg_passenger" depart="1188.60">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1982" type="bg_passenger" depart="1189.20">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1983" type="bg_passenger" depart="1189.80">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg1984" type="bg_passenger" depart="1190.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1985" type="bg_passenger" depart="1191.00">
        <route edges="B1C1 C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1986" type="bg_passenger" depart="1191.60">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg1987" type="bg_passenger" depart="1192.20">
        <route edges="B2C2 C2C3 C3C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg1988" type="bg_passenger" depart="1192.80">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg1989" type="bg_passenger" depart="1193.40">
        <route edges="D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1990" type="bg_passenger" depart="1194.00">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg1991" type="bg_passenger" depart="1194.60">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg1992" type="bg_passenger" depart="1195.20">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1993" type="bg_passenger" depart="1195.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4"/>
    </vehicle>
    <vehicle id="bg1994" type="bg_passenger" depart="1196.40">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1E1"/>
    </vehicle>
    <vehicle id="bg1995" type="bg_passenger" depart="1197.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg1996" type="bg_passenger" depart="1197.60">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg1997" type="bg_passenger" depart="1198.20">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg1998" type="bg_passenger" depart="1198.80">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1999" type="bg_passenger" depart="1199.40">
        <route edges="B4B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2000" type="bg_passenger" depart="1200.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2001" type="bg_passenger" depart="1200.60">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2002" type="bg_passenger" depart="1201.20">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg2003" type="bg_passenger" depart="1201.80">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2004" type="bg_passenger" depart="1202.40">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2005" type="bg_passenger" depart="1203.00">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2006" type="bg_passenger" depart="1203.60">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg2007" type="bg_passenger" depart="1204.20">
        <route edges="E3D3 D3D4 D4D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2008" type="bg_passenger" depart="1204.80">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2009" type="bg_passenger" depart="1205.40">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2010" type="bg_passenger" depart="1206.00">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2011" type="bg_passenger" depart="1206.60">
        <route edges="B5C5 C5C4 C4C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2012" type="bg_passenger" depart="1207.20">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2013" type="bg_passenger" depart="1207.80">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg2014" type="bg_passenger" depart="1208.40">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2015" type="bg_passenger" depart="1209.00">
        <route edges="B6B5 B5B4 B4C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2016" type="bg_passenger" depart="1209.60">
        <route edges="E4F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2017" type="bg_passenger" depart="1210.20">
        <route edges="E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2018" type="bg_passenger" depart="1210.80">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2019" type="bg_passenger" depart="1211.40">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2020" type="bg_passenger" depart="1212.00">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2021" type="bg_passenger" depart="1212.60">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg2022" type="bg_passenger" depart="1213.20">
        <route edges="G6F6 F6E6 E6E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2023" type="bg_passenger" depart="1213.80">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2024" type="bg_passenger" depart="1214.40">
        <route edges="D3E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2025" type="bg_passenger" depart="1215.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2026" type="bg_passenger" depart="1215.60">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2027" type="bg_passenger" depart="1216.20">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2028" type="bg_passenger" depart="1216.80">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2029" type="bg_passenger" depart="1217.40">
        <route edges="D6C6 C6B6 B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2030" type="bg_passenger" depart="1218.00">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2031" type="bg_passenger" depart="1218.60">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2032" type="bg_passenger" depart="1219.20">
        <route edges="C3D3 D3D4 D4D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg2033" type="bg_passenger" depart="1219.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2034" type="bg_passenger" depart="1220.40">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2035" type="bg_passenger" depart="1221.00">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg2036" type="bg_passenger" depart="1221.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2037" type="bg_passenger" depart="1222.20">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2038" type="bg_passenger" depart="1222.80">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg2039" type="bg_passenger" depart="1223.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg2040" type="bg_passenger" depart="1224.00">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2041" type="bg_passenger" depart="1224.60">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg2042" type="bg_passenger" depart="1225.20">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2043" type="bg_passenger" depart="1225.80">
        <route edges="D5D4 D4D3 D3D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2044" type="bg_passenger" depart="1226.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg2045" type="bg_passenger" depart="1227.00">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg2046" type="bg_passenger" depart="1227.60">
        <route edges="F4F3 F3E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2047" type="bg_passenger" depart="1228.20">
        <route edges="C4B4 B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2048" type="bg_passenger" depart="1228.80">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2049" type="bg_passenger" depart="1229.40">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2050" type="bg_passenger" depart="1230.00">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2051" type="bg_passenger" depart="1230.60">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2052" type="bg_passenger" depart="1231.20">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2053" type="bg_passenger" depart="1231.80">
        <route edges="E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2054" type="bg_passenger" depart="1232.40">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg2055" type="bg_passenger" depart="1233.00">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2056" type="bg_passenger" depart="1233.60">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2057" type="bg_passenger" depart="1234.20">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2058" type="bg_passenger" depart="1234.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2059" type="bg_passenger" depart="1235.40">
        <route edges="F1F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2060" type="bg_passenger" depart="1236.00">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2061" type="bg_passenger" depart="1236.60">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2062" type="bg_passenger" depart="1237.20">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2063" type="bg_passenger" depart="1237.80">
        <route edges="E0F0 F0G0 G0G1 G1G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg2064" type="bg_passenger" depart="1238.40">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2065" type="bg_passenger" depart="1239.00">
        <route edges="E5E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2066" type="bg_passenger" depart="1239.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2067" type="bg_passenger" depart="1240.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2068" type="bg_passenger" depart="1240.80">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg2069" type="bg_passenger" depart="1241.40">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2070" type="bg_passenger" depart="1242.00">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg2071" type="bg_passenger" depart="1242.60">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg2072" type="bg_passenger" depart="1243.20">
        <route edges="E3E4 E4E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2073" type="bg_passenger" depart="1243.80">
        <route edges="E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2074" type="bg_passenger" depart="1244.40">
        <route edges="B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2075" type="bg_passenger" depart="1245.00">
        <route edges="C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2076" type="bg_passenger" depart="1245.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2077" type="bg_passenger" depart="1246.20">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2078" type="bg_passenger" depart="1246.80">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2079" type="bg_passenger" depart="1247.40">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2080" type="bg_passenger" depart="1248.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2081" type="bg_passenger" depart="1248.60">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2082" type="bg_passenger" depart="1249.20">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2083" type="bg_passenger" depart="1249.80">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2084" type="bg_passenger" depart="1250.40">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg2085" type="bg_passenger" depart="1251.00">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2086" type="bg_passenger" depart="1251.60">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg2087" type="bg_passenger" depart="1252.20">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2088" type="bg_passenger" depart="1252.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2089" type="bg_passenger" depart="1253.40">
        <route edges="E5E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2090" type="bg_passenger" depart="1254.00">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2091" type="bg_passenger" depart="1254.60">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2092" type="bg_passenger" depart="1255.20">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg2093" type="bg_passenger" depart="1255.80">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg2094" type="bg_passenger" depart="1256.40">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg2095" type="bg_passenger" depart="1257.00">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2096" type="bg_passenger" depart="1257.60">
        <route edges="G2F2 F2E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2097" type="bg_passenger" depart="1258.20">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2098" type="bg_passenger" depart="1258.80">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg2099" type="bg_passenger" depart="1259.40">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2100" type="bg_passenger" depart="1260.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2101" type="bg_passenger" depart="1260.60">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2102" type="bg_passenger" depart="1261.20">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2103" type="bg_passenger" depart="1261.80">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg2104" type="bg_passenger" depart="1262.40">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2105" type="bg_passenger" depart="1263.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg2106" type="bg_passenger" depart="1263.60">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg2107" type="bg_passenger" depart="1264.20">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2108" type="bg_passenger" depart="1264.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2109" type="bg_passenger" depart="1265.40">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg2110" type="bg_passenger" depart="1266.00">
        <route edges="G1F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2111" type="bg_passenger" depart="1266.60">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2112" type="bg_passenger" depart="1267.20">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2113" type="bg_passenger" depart="1267.80">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2114" type="bg_passenger" depart="1268.40">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2115" type="bg_passenger" depart="1269.00">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4E4"/>
    </vehicle>
    <vehicle id="bg2116" type="bg_passenger" depart="1269.60">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2117" type="bg_passenger" depart="1270.20">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2118" type="bg_passenger" depart="1270.80">
        <route edges="F2E2 E2E3 E3E4 E4E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2119" type="bg_passenger" depart="1271.40">
        <route edges="C5D5 D5E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2120" type="bg_passenger" depart="1272.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg2121" type="bg_passenger" depart="1272.60">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2122" type="bg_passenger" depart="1273.20">
        <route edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2123" type="bg_passenger" depart="1273.80">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2124" type="bg_passenger" depart="1274.40">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2125" type="bg_passenger" depart="1275.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2126" type="bg_passenger" depart="1275.60">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg2127" type="bg_passenger" depart="1276.20">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2128" type="bg_passenger" depart="1276.80">
        <route edges="A3B3 B3B4 B4B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg2129" type="bg_passenger" depart="1277.40">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg2130" type="bg_passenger" depart="1278.00">
        <route edges="D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2131" type="bg_passenger" depart="1278.60">
        <route edges="G2F2 F2F3 F3F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2132" type="bg_passenger" depart="1279.20">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2133" type="bg_passenger" depart="1279.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2134" type="bg_passenger" depart="1280.40">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg2135" type="bg_passenger" depart="1281.00">
        <route edges="D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2136" type="bg_passenger" depart="1281.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2137" type="bg_passenger" depart="1282.20">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg2138" type="bg_passenger" depart="1282.80">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg2139" type="bg_passenger" depart="1283.40">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2140" type="bg_passenger" depart="1284.00">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2141" type="bg_passenger" depart="1284.60">
        <route edges="G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2142" type="bg_passenger" depart="1285.20">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg2143" type="bg_passenger" depart="1285.80">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2144" type="bg_passenger" depart="1286.40">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2145" type="bg_passenger" depart="1287.00">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2146" type="bg_passenger" depart="1287.60">
        <route edges="E4D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2147" type="bg_passenger" depart="1288.20">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2148" type="bg_passenger" depart="1288.80">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2149" type="bg_passenger" depart="1289.40">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2150" type="bg_passenger" depart="1290.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg2151" type="bg_passenger" depart="1290.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2152" type="bg_passenger" depart="1291.20">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg2153" type="bg_passenger" depart="1291.80">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2154" type="bg_passenger" depart="1292.40">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg2155" type="bg_passenger" depart="1293.00">
        <route edges="D1D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2156" type="bg_passenger" depart="1293.60">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2157" type="bg_passenger" depart="1294.20">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2158" type="bg_passenger" depart="1294.80">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg2159" type="bg_passenger" depart="1295.40">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2160" type="bg_passenger" depart="1296.00">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2161" type="bg_passenger" depart="1296.60">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2162" type="bg_passenger" depart="1297.20">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2163" type="bg_passenger" depart="1297.80">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2164" type="bg_passenger" depart="1298.40">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2165" type="bg_passenger" depart="1299.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2166" type="bg_passenger" depart="1299.60">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2167" type="bg_passenger" depart="1300.20">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2168" type="bg_passenger" depart="1300.80">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2169" type="bg_passenger" depart="1301.40">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2170" type="bg_passenger" depart="1302.00">
        <route edges="D2D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2171" type="bg_passenger" depart="1302.60">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2172" type="bg_passenger" depart="1303.20">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg2173" type="bg_passenger" depart="1303.80">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2174" type="bg_passenger" depart="1304.40">
        <route edges="E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2175" type="bg_passenger" depart="1305.00">
        <route edges="E6F6 F6G6 G6G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2176" type="bg_passenger" depart="1305.60">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg2177" type="bg_passenger" depart="1306.20">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg2178" type="bg_passenger" depart="1306.80">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2179" type="bg_passenger" depart="1307.40">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2180" type="bg_passenger" depart="1308.00">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2181" type="bg_passenger" depart="1308.60">
        <route edges="E3D3 D3C3 C3B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg2182" type="bg_passenger" depart="1309.20">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2183" type="bg_passenger" depart="1309.80">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2184" type="bg_passenger" depart="1310.40">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2185" type="bg_passenger" depart="1311.00">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2186" type="bg_passenger" depart="1311.60">
        <route edges="E5D5 D5C5 C5B5 B5B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2187" type="bg_passenger" depart="1312.20">
        <route edges="G1F1 F1E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2188" type="bg_passenger" depart="1312.80">
        <route edges="F4E4 E4E3 E3E2 E2E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2189" type="bg_passenger" depart="1313.40">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg2190" type="bg_passenger" depart="1314.00">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg2191" type="bg_passenger" depart="1314.60">
        <route edges="D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2192" type="bg_passenger" depart="1315.20">
        <route edges="C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2193" type="bg_passenger" depart="1315.80">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2194" type="bg_passenger" depart="1316.40">
        <route edges="B3C3 C3D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2195" type="bg_passenger" depart="1317.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg2196" type="bg_passenger" depart="1317.60">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg2197" type="bg_passenger" depart="1318.20">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2198" type="bg_passenger" depart="1318.80">
        <route edges="B4B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2199" type="bg_passenger" depart="1319.40">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2200" type="bg_passenger" depart="1320.00">
        <route edges="C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2201" type="bg_passenger" depart="1320.60">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg2202" type="bg_passenger" depart="1321.20">
        <route edges="F5G5 G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2203" type="bg_passenger" depart="1321.80">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2204" type="bg_passenger" depart="1322.40">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2205" type="bg_passenger" depart="1323.00">
        <route edges="D5E5 E5E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2206" type="bg_passenger" depart="1323.60">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2207" type="bg_passenger" depart="1324.20">
        <route edges="D3D4 D4E4 E4F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg2208" type="bg_passenger" depart="1324.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg2209" type="bg_passenger" depart="1325.40">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2210" type="bg_passenger" depart="1326.00">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg2211" type="bg_passenger" depart="1326.60">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2212" type="bg_passenger" depart="1327.20">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2213" type="bg_passenger" depart="1327.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2214" type="bg_passenger" depart="1328.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2215" type="bg_passenger" depart="1329.00">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2216" type="bg_passenger" depart="1329.60">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2217" type="bg_passenger" depart="1330.20">
        <route edges="E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2218" type="bg_passenger" depart="1330.80">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2219" type="bg_passenger" depart="1331.40">
        <route edges="B2B3 B3B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2220" type="bg_passenger" depart="1332.00">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg2221" type="bg_passenger" depart="1332.60">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg2222" type="bg_passenger" depart="1333.20">
        <route edges="G1G2 G2G3 G3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg2223" type="bg_passenger" depart="1333.80">
        <route edges="F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2224" type="bg_passenger" depart="1334.40">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2225" type="bg_passenger" depart="1335.00">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2226" type="bg_passenger" depart="1335.60">
        <route edges="C3C4 C4C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2227" type="bg_passenger" depart="1336.20">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg2228" type="bg_passenger" depart="1336.80">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg2229" type="bg_passenger" depart="1337.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2230" type="bg_passenger" depart="1338.00">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2231" type="bg_passenger" depart="1338.60">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg2232" type="bg_passenger" depart="1339.20">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2233" type="bg_passenger" depart="1339.80">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2234" type="bg_passenger" depart="1340.40">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2235" type="bg_passenger" depart="1341.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg2236" type="bg_passenger" depart="1341.60">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2237" type="bg_passenger" depart="1342.20">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg2238" type="bg_passenger" depart="1342.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2239" type="bg_passenger" depart="1343.40">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg2240" type="bg_passenger" depart="1344.00">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg2241" type="bg_passenger" depart="1344.60">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2242" type="bg_passenger" depart="1345.20">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg2243" type="bg_passenger" depart="1345.80">
        <route edges="D2E2 E2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2244" type="bg_passenger" depart="1346.40">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2245" type="bg_passenger" depart="1347.00">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg2246" type="bg_passenger" depart="1347.60">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg2247" type="bg_passenger" depart="1348.20">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2248" type="bg_passenger" depart="1348.80">
        <route edges="F1F2 F2F3 F3E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2249" type="bg_passenger" depart="1349.40">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2250" type="bg_passenger" depart="1350.00">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2251" type="bg_passenger" depart="1350.60">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg2252" type="bg_passenger" depart="1351.20">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2253" type="bg_passenger" depart="1351.80">
        <route edges="G1F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2254" type="bg_passenger" depart="1352.40">
        <route edges="D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2255" type="bg_passenger" depart="1353.00">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2256" type="bg_passenger" depart="1353.60">
        <route edges="G2F2 F2F3 F3F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2257" type="bg_passenger" depart="1354.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2258" type="bg_passenger" depart="1354.80">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2259" type="bg_passenger" depart="1355.40">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2260" type="bg_passenger" depart="1356.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2261" type="bg_passenger" depart="1356.60">
        <route edges="C5C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg2262" type="bg_passenger" depart="1357.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2263" type="bg_passenger" depart="1357.80">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg2264" type="bg_passenger" depart="1358.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2265" type="bg_passenger" depart="1359.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2266" type="bg_passenger" depart="1359.60">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg2267" type="bg_passenger" depart="1360.20">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2268" type="bg_passenger" depart="1360.80">
        <route edges="G0G1 G1G2 G2F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2269" type="bg_passenger" depart="1361.40">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2270" type="bg_passenger" depart="1362.00">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2271" type="bg_passenger" depart="1362.60">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg2272" type="bg_passenger" depart="1363.20">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2273" type="bg_passenger" depart="1363.80">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2274" type="bg_passenger" depart="1364.40">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg2275" type="bg_passenger" depart="1365.00">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2276" type="bg_passenger" depart="1365.60">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2277" type="bg_passenger" depart="1366.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg2278" type="bg_passenger" depart="1366.80">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg2279" type="bg_passenger" depart="1367.40">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2280" type="bg_passenger" depart="1368.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg2281" type="bg_passenger" depart="1368.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2282" type="bg_passenger" depart="1369.20">
        <route edges="F4G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2283" type="bg_passenger" depart="1369.80">
        <route edges="D6D5 D5C5 C5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2284" type="bg_passenger" depart="1370.40">
        <route edges="D5D4 D4C4 C4B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2285" type="bg_passenger" depart="1371.00">
        <route edges="F2F3 F3E3 E3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2286" type="bg_passenger" depart="1371.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2287" type="bg_passenger" depart="1372.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2288" type="bg_passenger" depart="1372.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2289" type="bg_passenger" depart="1373.40">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2290" type="bg_passenger" depart="1374.00">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg2291" type="bg_passenger" depart="1374.60">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2292" type="bg_passenger" depart="1375.20">
        <route edges="D4E4 E4F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2293" type="bg_passenger" depart="1375.80">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2294" type="bg_passenger" depart="1376.40">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2295" type="bg_passenger" depart="1377.00">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg2296" type="bg_passenger" depart="1377.60">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg2297" type="bg_passenger" depart="1378.20">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2298" type="bg_passenger" depart="1378.80">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg2299" type="bg_passenger" depart="1379.40">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2300" type="bg_passenger" depart="1380.00">
        <route edges="G6F6 F6E6 E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2301" type="bg_passenger" depart="1380.60">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2302" type="bg_passenger" depart="1381.20">
        <route edges="F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg2303" type="bg_passenger" depart="1381.80">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2304" type="bg_passenger" depart="1382.40">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2305" type="bg_passenger" depart="1383.00">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2306" type="bg_passenger" depart="1383.60">
        <route edges="E1E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg2307" type="bg_passenger" depart="1384.20">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2308" type="bg_passenger" depart="1384.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2309" type="bg_passenger" depart="1385.40">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2310" type="bg_passenger" depart="1386.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2311" type="bg_passenger" depart="1386.60">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2312" type="bg_passenger" depart="1387.20">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg2313" type="bg_passenger" depart="1387.80">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg2314" type="bg_passenger" depart="1388.40">
        <route edges="F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2315" type="bg_passenger" depart="1389.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2316" type="bg_passenger" depart="1389.60">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2317" type="bg_passenger" depart="1390.20">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2318" type="bg_passenger" depart="1390.80">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2319" type="bg_passenger" depart="1391.40">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2320" type="bg_passenger" depart="1392.00">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg2321" type="bg_passenger" depart="1392.60">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2322" type="bg_passenger" depart="1393.20">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2323" type="bg_passenger" depart="1393.80">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg2324" type="bg_passenger" depart="1394.40">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg2325" type="bg_passenger" depart="1395.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg2326" type="bg_passenger" depart="1395.60">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2327" type="bg_passenger" depart="1396.20">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg2328" type="bg_passenger" depart="1396.80">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2329" type="bg_passenger" depart="1397.40">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg2330" type="bg_passenger" depart="1398.00">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2331" type="bg_passenger" depart="1398.60">
        <route edges="A2B2 B2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg2332" type="bg_passenger" depart="1399.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2333" type="bg_passenger" depart="1399.80">
        <route edges="C2D2 D2E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2334" type="bg_passenger" depart="1400.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2335" type="bg_passenger" depart="1401.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2336" type="bg_passenger" depart="1401.60">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2337" type="bg_passenger" depart="1402.20">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg2338" type="bg_passenger" depart="1402.80">
        <route edges="D4D5 D5E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2339" type="bg_passenger" depart="1403.40">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2340" type="bg_passenger" depart="1404.00">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2341" type="bg_passenger" depart="1404.60">
        <route edges="D4C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg2342" type="bg_passenger" depart="1405.20">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg2343" type="bg_passenger" depart="1405.80">
        <route edges="E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2344" type="bg_passenger" depart="1406.40">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2345" type="bg_passenger" depart="1407.00">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2346" type="bg_passenger" depart="1407.60">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2347" type="bg_passenger" depart="1408.20">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2348" type="bg_passenger" depart="1408.80">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg2349" type="bg_passenger" depart="1409.40">
        <route edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2350" type="bg_passenger" depart="1410.00">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2351" type="bg_passenger" depart="1410.60">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2352" type="bg_passenger" depart="1411.20">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2353" type="bg_passenger" depart="1411.80">
        <route edges="F5E5 E5D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2354" type="bg_passenger" depart="1412.40">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2355" type="bg_passenger" depart="1413.00">
        <route edges="A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2356" type="bg_passenger" depart="1413.60">
        <route edges="G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2357" type="bg_passenger" depart="1414.20">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg2358" type="bg_passenger" depart="1414.80">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2359" type="bg_passenger" depart="1415.40">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2360" type="bg_passenger" depart="1416.00">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg2361" type="bg_passenger" depart="1416.60">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2362" type="bg_passenger" depart="1417.20">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2363" type="bg_passenger" depart="1417.80">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2364" type="bg_passenger" depart="1418.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg2365" type="bg_passenger" depart="1419.00">
        <route edges="F4F3 F3F2 F2F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2366" type="bg_passenger" depart="1419.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2367" type="bg_passenger" depart="1420.20">
        <route edges="F4G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2368" type="bg_passenger" depart="1420.80">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2369" type="bg_passenger" depart="1421.40">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2370" type="bg_passenger" depart="1422.00">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2371" type="bg_passenger" depart="1422.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg2372" type="bg_passenger" depart="1423.20">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2373" type="bg_passenger" depart="1423.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2374" type="bg_passenger" depart="1424.40">
        <route edges="F2E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2375" type="bg_passenger" depart="1425.00">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2376" type="bg_passenger" depart="1425.60">
        <route edges="D1D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg2377" type="bg_passenger" depart="1426.20">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2378" type="bg_passenger" depart="1426.80">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2379" type="bg_passenger" depart="1427.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2380" type="bg_passenger" depart="1428.00">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2381" type="bg_passenger" depart="1428.60">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2382" type="bg_passenger" depart="1429.20">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2383" type="bg_passenger" depart="1429.80">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2384" type="bg_passenger" depart="1430.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg2385" type="bg_passenger" depart="1431.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2386" type="bg_passenger" depart="1431.60">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg2387" type="bg_passenger" depart="1432.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2388" type="bg_passenger" depart="1432.80">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2389" type="bg_passenger" depart="1433.40">
        <route edges="F4E4 E4D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2390" type="bg_passenger" depart="1434.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2391" type="bg_passenger" depart="1434.60">
        <route edges="E1E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2392" type="bg_passenger" depart="1435.20">
        <route edges="E4F4 F4G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2393" type="bg_passenger" depart="1435.80">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg2394" type="bg_passenger" depart="1436.40">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2395" type="bg_passenger" depart="1437.00">
        <route edges="F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2396" type="bg_passenger" depart="1437.60">
        <route edges="C5C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg2397" type="bg_passenger" depart="1438.20">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2398" type="bg_passenger" depart="1438.80">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2399" type="bg_passenger" depart="1439.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg2400" type="bg_passenger" depart="1440.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2401" type="bg_passenger" depart="1440.60">
        <route edges="F4G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg2402" type="bg_passenger" depart="1441.20">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg2403" type="bg_passenger" depart="1441.80">
        <route edges="F3F2 F2G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2404" type="bg_passenger" depart="1442.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2405" type="bg_passenger" depart="1443.00">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg2406" type="bg_passenger" depart="1443.60">
        <route edges="G4G3 G3G2 G2G1 G1F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2407" type="bg_passenger" depart="1444.20">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg2408" type="bg_passenger" depart="1444.80">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2409" type="bg_passenger" depart="1445.40">
        <route edges="C1C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg2410" type="bg_passenger" depart="1446.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg2411" type="bg_passenger" depart="1446.60">
        <route edges="G4F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg2412" type="bg_passenger" depart="1447.20">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2413" type="bg_passenger" depart="1447.80">
        <route edges="C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2414" type="bg_passenger" depart="1448.40">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2415" type="bg_passenger" depart="1449.00">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg2416" type="bg_passenger" depart="1449.60">
        <route edges="D6D5 D5D4 D4D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg2417" type="bg_passenger" depart="1450.20">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2418" type="bg_passenger" depart="1450.80">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2419" type="bg_passenger" depart="1451.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg2420" type="bg_passenger" depart="1452.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2421" type="bg_passenger" depart="1452.60">
        <route edges="D4D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2422" type="bg_passenger" depart="1453.20">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2423" type="bg_passenger" depart="1453.80">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2424" type="bg_passenger" depart="1454.40">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2425" type="bg_passenger" depart="1455.00">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2426" type="bg_passenger" depart="1455.60">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2427" type="bg_passenger" depart="1456.20">
        <route edges="D3D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2428" type="bg_passenger" depart="1456.80">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2429" type="bg_passenger" depart="1457.40">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2430" type="bg_passenger" depart="1458.00">
        <route edges="C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg2431" type="bg_passenger" depart="1458.60">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg2432" type="bg_passenger" depart="1459.20">
        <route edges="D4E4 E4F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2433" type="bg_passenger" depart="1459.80">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg2434" type="bg_passenger" depart="1460.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2435" type="bg_passenger" depart="1461.00">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg2436" type="bg_passenger" depart="1461.60">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2437" type="bg_passenger" depart="1462.20">
        <route edges="C5B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2438" type="bg_passenger" depart="1462.80">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2439" type="bg_passenger" depart="1463.40">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg2440" type="bg_passenger" depart="1464.00">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg2441" type="bg_passenger" depart="1464.60">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2442" type="bg_passenger" depart="1465.20">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2443" type="bg_passenger" depart="1465.80">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2444" type="bg_passenger" depart="1466.40">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2445" type="bg_passenger" depart="1467.00">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2446" type="bg_passenger" depart="1467.60">
        <route edges="D4D3 D3E3 E3F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2447" type="bg_passenger" depart="1468.20">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2448" type="bg_passenger" depart="1468.80">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2449" type="bg_passenger" depart="1469.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2450" type="bg_passenger" depart="1470.00">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2451" type="bg_passenger" depart="1470.60">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2452" type="bg_passenger" depart="1471.20">
        <route edges="G5F5 F5E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2453" type="bg_passenger" depart="1471.80">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2454" type="bg_passenger" depart="1472.40">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2455" type="bg_passenger" depart="1473.00">
        <route edges="F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2456" type="bg_passenger" depart="1473.60">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg2457" type="bg_passenger" depart="1474.20">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2458" type="bg_passenger" depart="1474.80">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2459" type="bg_passenger" depart="1475.40">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2460" type="bg_passenger" depart="1476.00">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2461" type="bg_passenger" depart="1476.60">
        <route edges="F2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2462" type="bg_passenger" depart="1477.20">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg2463" type="bg_passenger" depart="1477.80">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2464" type="bg_passenger" depart="1478.40">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2465" type="bg_passenger" depart="1479.00">
        <route edges="C6C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2466" type="bg_passenger" depart="1479.60">
        <route edges="C5D5 D5D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2467" type="bg_passenger" depart="1480.20">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2468" type="bg_passenger" depart="1480.80">
        <route edges="D2C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg2469" type="bg_passenger" depart="1481.40">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2470" type="bg_passenger" depart="1482.00">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2471" type="bg_passenger" depart="1482.60">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg2472" type="bg_passenger" depart="1483.20">
        <route edges="C6D6 D6D5 D5D4 D4C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg2473" type="bg_passenger" depart="1483.80">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2474" type="bg_passenger" depart="1484.40">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg2475" type="bg_passenger" depart="1485.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2476" type="bg_passenger" depart="1485.60">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg2477" type="bg_passenger" depart="1486.20">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2478" type="bg_passenger" depart="1486.80">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5E4 E4D4"/>
    </vehicle>
    <vehicle id="bg2479" type="bg_passenger" depart="1487.40">
        <route edges="C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2480" type="bg_passenger" depart="1488.00">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2481" type="bg_passenger" depart="1488.60">
        <route edges="G1F1 F1E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg2482" type="bg_passenger" depart="1489.20">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2483" type="bg_passenger" depart="1489.80">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg2484" type="bg_passenger" depart="1490.40">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg2485" type="bg_passenger" depart="1491.00">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2486" type="bg_passenger" depart="1491.60">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2487" type="bg_passenger" depart="1492.20">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2488" type="bg_passenger" depart="1492.80">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2489" type="bg_passenger" depart="1493.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2490" type="bg_passenger" depart="1494.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2491" type="bg_passenger" depart="1494.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2492" type="bg_passenger" depart="1495.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg2493" type="bg_passenger" depart="1495.80">
        <route edges="F2E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2494" type="bg_passenger" depart="1496.40">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2495" type="bg_passenger" depart="1497.00">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2496" type="bg_passenger" depart="1497.60">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2497" type="bg_passenger" depart="1498.20">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2498" type="bg_passenger" depart="1498.80">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2499" type="bg_passenger" depart="1499.40">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg2500" type="bg_passenger" depart="1500.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2501" type="bg_passenger" depart="1500.60">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2502" type="bg_passenger" depart="1501.20">
        <route edges="F0F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2503" type="bg_passenger" depart="1501.80">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg2504" type="bg_passenger" depart="1502.40">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg2505" type="bg_passenger" depart="1503.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2506" type="bg_passenger" depart="1503.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg2507" type="bg_passenger" depart="1504.20">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2508" type="bg_passenger" depart="1504.80">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2509" type="bg_passenger" depart="1505.40">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg2510" type="bg_passenger" depart="1506.00">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg2511" type="bg_passenger" depart="1506.60">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2512" type="bg_passenger" depart="1507.20">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2513" type="bg_passenger" depart="1507.80">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2514" type="bg_passenger" depart="1508.40">
        <route edges="E3E4 E4F4 F4G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2515" type="bg_passenger" depart="1509.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2516" type="bg_passenger" depart="1509.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2517" type="bg_passenger" depart="1510.20">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2518" type="bg_passenger" depart="1510.80">
        <route edges="A3B3 B3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2519" type="bg_passenger" depart="1511.40">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg2520" type="bg_passenger" depart="1512.00">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg2521" type="bg_passenger" depart="1512.60">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2522" type="bg_passenger" depart="1513.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg2523" type="bg_passenger" depart="1513.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2524" type="bg_passenger" depart="1514.40">
        <route edges="A4A5 A5A6 A6B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2525" type="bg_passenger" depart="1515.00">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg2526" type="bg_passenger" depart="1515.60">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2527" type="bg_passenger" depart="1516.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2528" type="bg_passenger" depart="1516.80">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2529" type="bg_passenger" depart="1517.40">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2530" type="bg_passenger" depart="1518.00">
        <route edges="B5C5 C5D5 D5D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2531" type="bg_passenger" depart="1518.60">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2532" type="bg_passenger" depart="1519.20">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg2533" type="bg_passenger" depart="1519.80">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg2534" type="bg_passenger" depart="1520.40">
        <route edges="G4F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2535" type="bg_passenger" depart="1521.00">
        <route edges="D3D2 D2C2 C2C3 C3C4 C4C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2536" type="bg_passenger" depart="1521.60">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2537" type="bg_passenger" depart="1522.20">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg2538" type="bg_passenger" depart="1522.80">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg2539" type="bg_passenger" depart="1523.40">
        <route edges="C0D0 D0E0 E0E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2540" type="bg_passenger" depart="1524.00">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2541" type="bg_passenger" depart="1524.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2542" type="bg_passenger" depart="1525.20">
        <route edges="B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg2543" type="bg_passenger" depart="1525.80">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2544" type="bg_passenger" depart="1526.40">
        <route edges="E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2545" type="bg_passenger" depart="1527.00">
        <route edges="E3E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg2546" type="bg_passenger" depart="1527.60">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg2547" type="bg_passenger" depart="1528.20">
        <route edges="E1D1 D1D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2548" type="bg_passenger" depart="1528.80">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2549" type="bg_passenger" depart="1529.40">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2550" type="bg_passenger" depart="1530.00">
        <route edges="D1C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2551" type="bg_passenger" depart="1530.60">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2552" type="bg_passenger" depart="1531.20">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2553" type="bg_passenger" depart="1531.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2554" type="bg_passenger" depart="1532.40">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2555" type="bg_passenger" depart="1533.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2556" type="bg_passenger" depart="1533.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4 E4D4"/>
    </vehicle>
    <vehicle id="bg2557" type="bg_passenger" depart="1534.20">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg2558" type="bg_passenger" depart="1534.80">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg2559" type="bg_passenger" depart="1535.40">
        <route edges="F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2560" type="bg_passenger" depart="1536.00">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg2561" type="bg_passenger" depart="1536.60">
        <route edges="G2F2 F2E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2562" type="bg_passenger" depart="1537.20">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2563" type="bg_passenger" depart="1537.80">
        <route edges="E3D3 D3D4 D4D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2564" type="bg_passenger" depart="1538.40">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2565" type="bg_passenger" depart="1539.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2566" type="bg_passenger" depart="1539.60">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg2567" type="bg_passenger" depart="1540.20">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg2568" type="bg_passenger" depart="1540.80">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg2569" type="bg_passenger" depart="1541.40">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg2570" type="bg_passenger" depart="1542.00">
        <route edges="E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2571" type="bg_passenger" depart="1542.60">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2572" type="bg_passenger" depart="1543.20">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2573" type="bg_passenger" depart="1543.80">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2574" type="bg_passenger" depart="1544.40">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2575" type="bg_passenger" depart="1545.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg2576" type="bg_passenger" depart="1545.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg2577" type="bg_passenger" depart="1546.20">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2578" type="bg_passenger" depart="1546.80">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2579" type="bg_passenger" depart="1547.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg2580" type="bg_passenger" depart="1548.00">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2581" type="bg_passenger" depart="1548.60">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg2582" type="bg_passenger" depart="1549.20">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2583" type="bg_passenger" depart="1549.80">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2584" type="bg_passenger" depart="1550.40">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2585" type="bg_passenger" depart="1551.00">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg2586" type="bg_passenger" depart="1551.60">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2587" type="bg_passenger" depart="1552.20">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2588" type="bg_passenger" depart="1552.80">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2589" type="bg_passenger" depart="1553.40">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2590" type="bg_passenger" depart="1554.00">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2591" type="bg_passenger" depart="1554.60">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg2592" type="bg_passenger" depart="1555.20">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2593" type="bg_passenger" depart="1555.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2594" type="bg_passenger" depart="1556.40">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg2595" type="bg_passenger" depart="1557.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2596" type="bg_passenger" depart="1557.60">
        <route edges="G3G2 G2G1 G1F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2597" type="bg_passenger" depart="1558.20">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2598" type="bg_passenger" depart="1558.80">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2599" type="bg_passenger" depart="1559.40">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg2600" type="bg_passenger" depart="1560.00">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2601" type="bg_passenger" depart="1560.60">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2602" type="bg_passenger" depart="1561.20">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg2603" type="bg_passenger" depart="1561.80">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2604" type="bg_passenger" depart="1562.40">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2605" type="bg_passenger" depart="1563.00">
        <route edges="F1E1 E1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg2606" type="bg_passenger" depart="1563.60">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2607" type="bg_passenger" depart="1564.20">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg2608" type="bg_passenger" depart="1564.80">
        <route edges="D0D1 D1D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2609" type="bg_passenger" depart="1565.40">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2610" type="bg_passenger" depart="1566.00">
        <route edges="D3D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg2611" type="bg_passenger" depart="1566.60">
        <route edges="C2B2 B2A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2612" type="bg_passenger" depart="1567.20">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2613" type="bg_passenger" depart="1567.80">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2614" type="bg_passenger" depart="1568.40">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg2615" type="bg_passenger" depart="1569.00">
        <route edges="D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2616" type="bg_passenger" depart="1569.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2617" type="bg_passenger" depart="1570.20">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2618" type="bg_passenger" depart="1570.80">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2619" type="bg_passenger" depart="1571.40">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2620" type="bg_passenger" depart="1572.00">
        <route edges="C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2621" type="bg_passenger" depart="1572.60">
        <route edges="E4E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2622" type="bg_passenger" depart="1573.20">
        <route edges="B3C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg2623" type="bg_passenger" depart="1573.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg2624" type="bg_passenger" depart="1574.40">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2625" type="bg_passenger" depart="1575.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2626" type="bg_passenger" depart="1575.60">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg2627" type="bg_passenger" depart="1576.20">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg2628" type="bg_passenger" depart="1576.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2629" type="bg_passenger" depart="1577.40">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg2630" type="bg_passenger" depart="1578.00">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg2631" type="bg_passenger" depart="1578.60">
        <route edges="B5C5 C5D5 D5D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2632" type="bg_passenger" depart="1579.20">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg2633" type="bg_passenger" depart="1579.80">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2634" type="bg_passenger" depart="1580.40">
        <route edges="G3G4 G4F4 F4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg2635" type="bg_passenger" depart="1581.00">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2636" type="bg_passenger" depart="1581.60">
        <route edges="F3G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg2637" type="bg_passenger" depart="1582.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg2638" type="bg_passenger" depart="1582.80">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2639" type="bg_passenger" depart="1583.40">
        <route edges="G3G2 G2F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2640" type="bg_passenger" depart="1584.00">
        <route edges="B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg2641" type="bg_passenger" depart="1584.60">
        <route edges="D5E5 E5E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2642" type="bg_passenger" depart="1585.20">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg2643" type="bg_passenger" depart="1585.80">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2644" type="bg_passenger" depart="1586.40">
        <route edges="D3C3 C3C4 C4C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2645" type="bg_passenger" depart="1587.00">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2646" type="bg_passenger" depart="1587.60">
        <route edges="D4C4 C4C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2647" type="bg_passenger" depart="1588.20">
        <route edges="G2F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2648" type="bg_passenger" depart="1588.80">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2649" type="bg_passenger" depart="1589.40">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg2650" type="bg_passenger" depart="1590.00">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2651" type="bg_passenger" depart="1590.60">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2652" type="bg_passenger" depart="1591.20">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg2653" type="bg_passenger" depart="1591.80">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2654" type="bg_passenger" depart="1592.40">
        <route edges="B3B4 B4B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2655" type="bg_passenger" depart="1593.00">
        <route edges="B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg2656" type="bg_passenger" depart="1593.60">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2657" type="bg_passenger" depart="1594.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2658" type="bg_passenger" depart="1594.80">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg2659" type="bg_passenger" depart="1595.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg2660" type="bg_passenger" depart="1596.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg2661" type="bg_passenger" depart="1596.60">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2662" type="bg_passenger" depart="1597.20">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg2663" type="bg_passenger" depart="1597.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg2664" type="bg_passenger" depart="1598.40">
        <route edges="B5A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2665" type="bg_passenger" depart="1599.00">
        <route edges="C1C2 C2C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2666" type="bg_passenger" depart="1599.60">
        <route edges="C4D4 D4E4 E4F4 F4G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2667" type="bg_passenger" depart="1600.20">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2668" type="bg_passenger" depart="1600.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1F1"/>
    </vehicle>
    <vehicle id="bg2669" type="bg_passenger" depart="1601.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg2670" type="bg_passenger" depart="1602.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2671" type="bg_passenger" depart="1602.60">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg2672" type="bg_passenger" depart="1603.20">
        <route edges="F3F2 F2F1 F1F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg2673" type="bg_passenger" depart="1603.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2674" type="bg_passenger" depart="1604.40">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2675" type="bg_passenger" depart="1605.00">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2676" type="bg_passenger" depart="1605.60">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2677" type="bg_passenger" depart="1606.20">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg2678" type="bg_passenger" depart="1606.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2679" type="bg_passenger" depart="1607.40">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg2680" type="bg_passenger" depart="1608.00">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2681" type="bg_passenger" depart="1608.60">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2682" type="bg_passenger" depart="1609.20">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2683" type="bg_passenger" depart="1609.80">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg2684" type="bg_passenger" depart="1610.40">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2685" type="bg_passenger" depart="1611.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg2686" type="bg_passenger" depart="1611.60">
        <route edges="C5C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2687" type="bg_passenger" depart="1612.20">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg2688" type="bg_passenger" depart="1612.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg2689" type="bg_passenger" depart="1613.40">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg2690" type="bg_passenger" depart="1614.00">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2691" type="bg_passenger" depart="1614.60">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2692" type="bg_passenger" depart="1615.20">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2693" type="bg_passenger" depart="1615.80">
        <route edges="C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2694" type="bg_passenger" depart="1616.40">
        <route edges="F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2695" type="bg_passenger" depart="1617.00">
        <route edges="F5E5 E5E4 E4E3 E3E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg2696" type="bg_passenger" depart="1617.60">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2697" type="bg_passenger" depart="1618.20">
        <route edges="F6E6 E6E5 E5E4 E4F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2698" type="bg_passenger" depart="1618.80">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2699" type="bg_passenger" depart="1619.40">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg2700" type="bg_passenger" depart="1620.00">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2701" type="bg_passenger" depart="1620.60">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg2702" type="bg_passenger" depart="1621.20">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg2703" type="bg_passenger" depart="1621.80">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2704" type="bg_passenger" depart="1622.40">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3"/>
    </vehicle>
    <vehicle id="bg2705" type="bg_passenger" depart="1623.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg2706" type="bg_passenger" depart="1623.60">
        <route edges="F5G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4"/>
    </vehicle>
    <vehicle id="bg2707" type="bg_passenger" depart="1624.20">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2708" type="bg_passenger" depart="1624.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2709" type="bg_passenger" depart="1625.40">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg2710" type="bg_passenger" depart="1626.00">
        <route edges="E3F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg2711" type="bg_passenger" depart="1626.60">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2712" type="bg_passenger" depart="1627.20">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg2713" type="bg_passenger" depart="1627.80">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2714" type="bg_passenger" depart="1628.40">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg2715" type="bg_passenger" depart="1629.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg2716" type="bg_passenger" depart="1629.60">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2717" type="bg_passenger" depart="1630.20">
        <route edges="F3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2718" type="bg_passenger" depart="1630.80">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2719" type="bg_passenger" depart="1631.40">
        <route edges="C5C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2720" type="bg_passenger" depart="1632.00">
        <route edges="G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2721" type="bg_passenger" depart="1632.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2722" type="bg_passenger" depart="1633.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg2723" type="bg_passenger" depart="1633.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2724" type="bg_passenger" depart="1634.40">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2725" type="bg_passenger" depart="1635.00">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2726" type="bg_passenger" depart="1635.60">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2727" type="bg_passenger" depart="1636.20">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2728" type="bg_passenger" depart="1636.80">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2729" type="bg_passenger" depart="1637.40">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2730" type="bg_passenger" depart="1638.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg2731" type="bg_passenger" depart="1638.60">
        <route edges="G4G5 G5F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2732" type="bg_passenger" depart="1639.20">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg2733" type="bg_passenger" depart="1639.80">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2734" type="bg_passenger" depart="1640.40">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2735" type="bg_passenger" depart="1641.00">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2736" type="bg_passenger" depart="1641.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2737" type="bg_passenger" depart="1642.20">
        <route edges="B0B1 B1B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2738" type="bg_passenger" depart="1642.80">
        <route edges="D3D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2739" type="bg_passenger" depart="1643.40">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg2740" type="bg_passenger" depart="1644.00">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg2741" type="bg_passenger" depart="1644.60">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg2742" type="bg_passenger" depart="1645.20">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4D4"/>
    </vehicle>
    <vehicle id="bg2743" type="bg_passenger" depart="1645.80">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg2744" type="bg_passenger" depart="1646.40">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2745" type="bg_passenger" depart="1647.00">
        <route edges="C2C3 C3C4 C4C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2746" type="bg_passenger" depart="1647.60">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg2747" type="bg_passenger" depart="1648.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2748" type="bg_passenger" depart="1648.80">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2749" type="bg_passenger" depart="1649.40">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2750" type="bg_passenger" depart="1650.00">
        <route edges="D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2751" type="bg_passenger" depart="1650.60">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg2752" type="bg_passenger" depart="1651.20">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg2753" type="bg_passenger" depart="1651.80">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2754" type="bg_passenger" depart="1652.40">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2755" type="bg_passenger" depart="1653.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2756" type="bg_passenger" depart="1653.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2757" type="bg_passenger" depart="1654.20">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2758" type="bg_passenger" depart="1654.80">
        <route edges="D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2759" type="bg_passenger" depart="1655.40">
        <route edges="B5B4 B4B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2760" type="bg_passenger" depart="1656.00">
        <route edges="C4C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg2761" type="bg_passenger" depart="1656.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg2762" type="bg_passenger" depart="1657.20">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2763" type="bg_passenger" depart="1657.80">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg2764" type="bg_passenger" depart="1658.40">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg2765" type="bg_passenger" depart="1659.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2766" type="bg_passenger" depart="1659.60">
        <route edges="F2F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2767" type="bg_passenger" depart="1660.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg2768" type="bg_passenger" depart="1660.80">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2769" type="bg_passenger" depart="1661.40">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg2770" type="bg_passenger" depart="1662.00">
        <route edges="F3G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2771" type="bg_passenger" depart="1662.60">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg2772" type="bg_passenger" depart="1663.20">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5E5"/>
    </vehicle>
    <vehicle id="bg2773" type="bg_passenger" depart="1663.80">
        <route edges="C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2774" type="bg_passenger" depart="1664.40">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2775" type="bg_passenger" depart="1665.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg2776" type="bg_passenger" depart="1665.60">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg2777" type="bg_passenger" depart="1666.20">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg2778" type="bg_passenger" depart="1666.80">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2779" type="bg_passenger" depart="1667.40">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg2780" type="bg_passenger" depart="1668.00">
        <route edges="D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2781" type="bg_passenger" depart="1668.60">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2782" type="bg_passenger" depart="1669.20">
        <route edges="C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2783" type="bg_passenger" depart="1669.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg2784" type="bg_passenger" depart="1670.40">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2785" type="bg_passenger" depart="1671.00">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2786" type="bg_passenger" depart="1671.60">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2787" type="bg_passenger" depart="1672.20">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2788" type="bg_passenger" depart="1672.80">
        <route edges="D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2789" type="bg_passenger" depart="1673.40">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2790" type="bg_passenger" depart="1674.00">
        <route edges="C1D1 D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg2791" type="bg_passenger" depart="1674.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg2792" type="bg_passenger" depart="1675.20">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2793" type="bg_passenger" depart="1675.80">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg2794" type="bg_passenger" depart="1676.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2795" type="bg_passenger" depart="1677.00">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2796" type="bg_passenger" depart="1677.60">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg2797" type="bg_passenger" depart="1678.20">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2798" type="bg_passenger" depart="1678.80">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2799" type="bg_passenger" depart="1679.40">
        <route edges="E6E5 E5E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2800" type="bg_passenger" depart="1680.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2801" type="bg_passenger" depart="1680.60">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg2802" type="bg_passenger" depart="1681.20">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2803" type="bg_passenger" depart="1681.80">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg2804" type="bg_passenger" depart="1682.40">
        <route edges="F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg2805" type="bg_passenger" depart="1683.00">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2806" type="bg_passenger" depart="1683.60">
        <route edges="B5C5 C5D5 D5E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg2807" type="bg_passenger" depart="1684.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2808" type="bg_passenger" depart="1684.80">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2809" type="bg_passenger" depart="1685.40">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg2810" type="bg_passenger" depart="1686.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg2811" type="bg_passenger" depart="1686.60">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg2812" type="bg_passenger" depart="1687.20">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg2813" type="bg_passenger" depart="1687.80">
        <route edges="D6D5 D5D4 D4D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg2814" type="bg_passenger" depart="1688.40">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2815" type="bg_passenger" depart="1689.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg2816" type="bg_passenger" depart="1689.60">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2817" type="bg_passenger" depart="1690.20">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg2818" type="bg_passenger" depart="1690.80">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2819" type="bg_passenger" depart="1691.40">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2820" type="bg_passenger" depart="1692.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg2821" type="bg_passenger" depart="1692.60">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2822" type="bg_passenger" depart="1693.20">
        <route edges="G6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg2823" type="bg_passenger" depart="1693.80">
        <route edges="C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg2824" type="bg_passenger" depart="1694.40">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg2825" type="bg_passenger" depart="1695.00">
        <route edges="A4B4 B4C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg2826" type="bg_passenger" depart="1695.60">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg2827" type="bg_passenger" depart="1696.20">
        <route edges="E4D4 D4D5 D5D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg2828" type="bg_passenger" depart="1696.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg2829" type="bg_passenger" depart="1697.40">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2830" type="bg_passenger" depart="1698.00">
        <route edges="D2C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2831" type="bg_passenger" depart="1698.60">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg2832" type="bg_passenger" depart="1699.20">
        <route edges="D1D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg2833" type="bg_passenger" depart="1699.80">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2834" type="bg_passenger" depart="1700.40">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2835" type="bg_passenger" depart="1701.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg2836" type="bg_passenger" depart="1701.60">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2837" type="bg_passenger" depart="1702.20">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2838" type="bg_passenger" depart="1702.80">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2839" type="bg_passenger" depart="1703.40">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2840" type="bg_passenger" depart="1704.00">
        <route edges="F2G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2841" type="bg_passenger" depart="1704.60">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg2842" type="bg_passenger" depart="1705.20">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2843" type="bg_passenger" depart="1705.80">
        <route edges="G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2844" type="bg_passenger" depart="1706.40">
        <route edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2845" type="bg_passenger" depart="1707.00">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg2846" type="bg_passenger" depart="1707.60">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2847" type="bg_passenger" depart="1708.20">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2848" type="bg_passenger" depart="1708.80">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2849" type="bg_passenger" depart="1709.40">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg2850" type="bg_passenger" depart="1710.00">
        <route edges="D1D0 D0E0 E0F0 F0G0 G0G1 G1G2"/>
    </vehicle>
    <vehicle id="bg2851" type="bg_passenger" depart="1710.60">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2852" type="bg_passenger" depart="1711.20">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg2853" type="bg_passenger" depart="1711.80">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2854" type="bg_passenger" depart="1712.40">
        <route edges="E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg2855" type="bg_passenger" depart="1713.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg2856" type="bg_passenger" depart="1713.60">
        <route edges="C2D2 D2E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2857" type="bg_passenger" depart="1714.20">
        <route edges="A4A5 A5B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg2858" type="bg_passenger" depart="1714.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg2859" type="bg_passenger" depart="1715.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg2860" type="bg_passenger" depart="1716.00">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg2861" type="bg_passenger" depart="1716.60">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2862" type="bg_passenger" depart="1717.20">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2863" type="bg_passenger" depart="1717.80">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg2864" type="bg_passenger" depart="1718.40">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg2865" type="bg_passenger" depart="1719.00">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg2866" type="bg_passenger" depart="1719.60">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2867" type="bg_passenger" depart="1720.20">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2868" type="bg_passenger" depart="1720.80">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg2869" type="bg_passenger" depart="1721.40">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg2870" type="bg_passenger" depart="1722.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg2871" type="bg_passenger" depart="1722.60">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg2872" type="bg_passenger" depart="1723.20">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg2873" type="bg_passenger" depart="1723.80">
        <route edges="D4C4 C4C3 C3C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2874" type="bg_passenger" depart="1724.40">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg2875" type="bg_passenger" depart="1725.00">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2876" type="bg_passenger" depart="1725.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg2877" type="bg_passenger" depart="1726.20">
        <route edges="B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2878" type="bg_passenger" depart="1726.80">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg2879" type="bg_passenger" depart="1727.40">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2880" type="bg_passenger" depart="1728.00">
        <route edges="F1F2 F2F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg2881" type="bg_passenger" depart="1728.60">
        <route edges="E2E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2882" type="bg_passenger" depart="1729.20">
        <route edges="E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2883" type="bg_passenger" depart="1729.80">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg2884" type="bg_passenger" depart="1730.40">
        <route edges="F2G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2885" type="bg_passenger" depart="1731.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2886" type="bg_passenger" depart="1731.60">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg2887" type="bg_passenger" depart="1732.20">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg2888" type="bg_passenger" depart="1732.80">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2889" type="bg_passenger" depart="1733.40">
        <route edges="D6C6 C6C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg2890" type="bg_passenger" depart="1734.00">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg2891" type="bg_passenger" depart="1734.60">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2892" type="bg_passenger" depart="1735.20">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg2893" type="bg_passenger" depart="1735.80">
        <route edges="D1E1 E1F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg2894" type="bg_passenger" depart="1736.40">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg2895" type="bg_passenger" depart="1737.00">
        <route edges="B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2896" type="bg_passenger" depart="1737.60">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg2897" type="bg_passenger" depart="1738.20">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4G4"/>
    </vehicle>
    <vehicle id="bg2898" type="bg_passenger" depart="1738.80">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg2899" type="bg_passenger" depart="1739.40">
        <route edges="G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2900" type="bg_passenger" depart="1740.00">
        <route edges="D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2901" type="bg_passenger" depart="1740.60">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg2902" type="bg_passenger" depart="1741.20">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg2903" type="bg_passenger" depart="1741.80">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2904" type="bg_passenger" depart="1742.40">
        <route edges="B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg2905" type="bg_passenger" depart="1743.00">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2906" type="bg_passenger" depart="1743.60">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2907" type="bg_passenger" depart="1744.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg2908" type="bg_passenger" depart="1744.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg2909" type="bg_passenger" depart="1745.40">
        <route edges="B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg2910" type="bg_passenger" depart="1746.00">
        <route edges="D1D2 D2D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg2911" type="bg_passenger" depart="1746.60">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg2912" type="bg_passenger" depart="1747.20">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2913" type="bg_passenger" depart="1747.80">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg2914" type="bg_passenger" depart="1748.40">
        <route edges="F1F2 F2F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg2915" type="bg_passenger" depart="1749.00">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2916" type="bg_passenger" depart="1749.60">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg2917" type="bg_passenger" depart="1750.20">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2918" type="bg_passenger" depart="1750.80">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg2919" type="bg_passenger" depart="1751.40">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg2920" type="bg_passenger" depart="1752.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg2921" type="bg_passenger" depart="1752.60">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg2922" type="bg_passenger" depart="1753.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg2923" type="bg_passenger" depart="1753.80">
        <route edges="C3D3 D3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2924" type="bg_passenger" depart="1754.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg2925" type="bg_passenger" depart="1755.00">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg2926" type="bg_passenger" depart="1755.60">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg2927" type="bg_passenger" depart="1756.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg2928" type="bg_passenger" depart="1756.80">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2929" type="bg_passenger" depart="1757.40">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2930" type="bg_passenger" depart="1758.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2931" type="bg_passenger" depart="1758.60">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2932" type="bg_passenger" depart="1759.20">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg2933" type="bg_passenger" depart="1759.80">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg2934" type="bg_passenger" depart="1760.40">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg2935" type="bg_passenger" depart="1761.00">
        <route edges="D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg2936" type="bg_passenger" depart="1761.60">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg2937" type="bg_passenger" depart="1762.20">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2938" type="bg_passenger" depart="1762.80">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2939" type="bg_passenger" depart="1763.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg2940" type="bg_passenger" depart="1764.00">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2941" type="bg_passenger" depart="1764.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg2942" type="bg_passenger" depart="1765.20">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg2943" type="bg_passenger" depart="1765.80">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg2944" type="bg_passenger" depart="1766.40">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg2945" type="bg_passenger" depart="1767.00">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg2946" type="bg_passenger" depart="1767.60">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg2947" type="bg_passenger" depart="1768.20">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg2948" type="bg_passenger" depart="1768.80">
        <route edges="G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg2949" type="bg_passenger" depart="1769.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg2950" type="bg_passenger" depart="1770.00">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg2951" type="bg_passenger" depart="1770.60">
        <route edges="D4D5 D5E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2952" type="bg_passenger" depart="1771.20">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2953" type="bg_passenger" depart="1771.80">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg2954" type="bg_passenger" depart="1772.40">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg2955" type="bg_passenger" depart="1773.00">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg2956" type="bg_passenger" depart="1773.60">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg2957" type="bg_passenger" depart="1774.20">
        <route edges="C4C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2958" type="bg_passenger" depart="1774.80">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg2959" type="bg_passenger" depart="1775.40">
        <route edges="D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg2960" type="bg_passenger" depart="1776.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg2961" type="bg_passenger" depart="1776.60">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg2962" type="bg_passenger" depart="1777.20">
        <route edges="B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg2963" type="bg_passenger" depart="1777.80">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2964" type="bg_passenger" depart="1778.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg2965" type="bg_passenger" depart="1779.00">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg2966" type="bg_passenger" depart="1779.60">
        <route edges="G4F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg2967" type="bg_passenger" depart="1780.20">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg2968" type="bg_passenger" depart="1780.80">
        <route edges="D4D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg2969" type="bg_passenger" depart="1781.40">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2970" type="bg_passenger" depart="1782.00">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg2971" type="bg_passenger" depart="1782.60">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg2972" type="bg_passenger" depart="1783.20">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg2973" type="bg_passenger" depart="1783.80">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg2974" type="bg_passenger" depart="1784.40">
        <route edges="F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg2975" type="bg_passenger" depart="1785.00">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg2976" type="bg_passenger" depart="1785.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg2977" type="bg_passenger" depart="1786.20">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2978" type="bg_passenger" depart="1786.80">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg2979" type="bg_passenger" depart="1787.40">
        <route edges="G3F3 F3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg2980" type="bg_passenger" depart="1788.00">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg2981" type="bg_passenger" depart="1788.60">
        <route edges="C4D4 D4E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg2982" type="bg_passenger" depart="1789.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg2983" type="bg_passenger" depart="1789.80">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg2984" type="bg_passenger" depart="1790.40">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg2985" type="bg_passenger" depart="1791.00">
        <route edges="G0G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg2986" type="bg_passenger" depart="1791.60">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg2987" type="bg_passenger" depart="1792.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg2988" type="bg_passenger" depart="1792.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg2989" type="bg_passenger" depart="1793.40">
        <route edges="D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg2990" type="bg_passenger" depart="1794.00">
        <route edges="F3G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg2991" type="bg_passenger" depart="1794.60">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg2992" type="bg_passenger" depart="1795.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg2993" type="bg_passenger" depart="1795.80">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg2994" type="bg_passenger" depart="1796.40">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg2995" type="bg_passenger" depart="1797.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg2996" type="bg_passenger" depart="1797.60">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg2997" type="bg_passenger" depart="1798.20">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1E1"/>
    </vehicle>
    <vehicle id="bg2998" type="bg_passenger" depart="1798.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg2999" type="bg_passenger" depart="1799.40">
        <route edges="A0A1 A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3000" type="bg_passenger" depart="1800.00">
        <route edges="B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg3001" type="bg_passenger" depart="1800.60">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3002" type="bg_passenger" depart="1801.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3003" type="bg_passenger" depart="1801.80">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3004" type="bg_passenger" depart="1802.40">
        <route edges="G1F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3005" type="bg_passenger" depart="1803.00">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3006" type="bg_passenger" depart="1803.60">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3007" type="bg_passenger" depart="1804.20">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3008" type="bg_passenger" depart="1804.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3009" type="bg_passenger" depart="1805.40">
        <route edges="D6E6 E6E5 E5E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3010" type="bg_passenger" depart="1806.00">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg3011" type="bg_passenger" depart="1806.60">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg3012" type="bg_passenger" depart="1807.20">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg3013" type="bg_passenger" depart="1807.80">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3014" type="bg_passenger" depart="1808.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3015" type="bg_passenger" depart="1809.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg3016" type="bg_passenger" depart="1809.60">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3017" type="bg_passenger" depart="1810.20">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3018" type="bg_passenger" depart="1810.80">
        <route edges="C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3019" type="bg_passenger" depart="1811.40">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3020" type="bg_passenger" depart="1812.00">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3021" type="bg_passenger" depart="1812.60">
        <route edges="F3E3 E3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3022" type="bg_passenger" depart="1813.20">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3023" type="bg_passenger" depart="1813.80">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3024" type="bg_passenger" depart="1814.40">
        <route edges="C5B5 B5B4 B4C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg3025" type="bg_passenger" depart="1815.00">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg3026" type="bg_passenger" depart="1815.60">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg3027" type="bg_passenger" depart="1816.20">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3028" type="bg_passenger" depart="1816.80">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3029" type="bg_passenger" depart="1817.40">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg3030" type="bg_passenger" depart="1818.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg3031" type="bg_passenger" depart="1818.60">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg3032" type="bg_passenger" depart="1819.20">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3033" type="bg_passenger" depart="1819.80">
        <route edges="D3D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3034" type="bg_passenger" depart="1820.40">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3035" type="bg_passenger" depart="1821.00">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3036" type="bg_passenger" depart="1821.60">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3037" type="bg_passenger" depart="1822.20">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3038" type="bg_passenger" depart="1822.80">
        <route edges="A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg3039" type="bg_passenger" depart="1823.40">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg3040" type="bg_passenger" depart="1824.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg3041" type="bg_passenger" depart="1824.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3042" type="bg_passenger" depart="1825.20">
        <route edges="C1D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3043" type="bg_passenger" depart="1825.80">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3044" type="bg_passenger" depart="1826.40">
        <route edges="E3E4 E4E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3045" type="bg_passenger" depart="1827.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3046" type="bg_passenger" depart="1827.60">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3047" type="bg_passenger" depart="1828.20">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3048" type="bg_passenger" depart="1828.80">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg3049" type="bg_passenger" depart="1829.40">
        <route edges="D3E3 E3E4 E4E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3050" type="bg_passenger" depart="1830.00">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg3051" type="bg_passenger" depart="1830.60">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3052" type="bg_passenger" depart="1831.20">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3053" type="bg_passenger" depart="1831.80">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3054" type="bg_passenger" depart="1832.40">
        <route edges="C3D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3055" type="bg_passenger" depart="1833.00">
        <route edges="B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3056" type="bg_passenger" depart="1833.60">
        <route edges="A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3057" type="bg_passenger" depart="1834.20">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3058" type="bg_passenger" depart="1834.80">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3059" type="bg_passenger" depart="1835.40">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3060" type="bg_passenger" depart="1836.00">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3061" type="bg_passenger" depart="1836.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3062" type="bg_passenger" depart="1837.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3063" type="bg_passenger" depart="1837.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3064" type="bg_passenger" depart="1838.40">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3065" type="bg_passenger" depart="1839.00">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3066" type="bg_passenger" depart="1839.60">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg3067" type="bg_passenger" depart="1840.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3068" type="bg_passenger" depart="1840.80">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg3069" type="bg_passenger" depart="1841.40">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg3070" type="bg_passenger" depart="1842.00">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3071" type="bg_passenger" depart="1842.60">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg3072" type="bg_passenger" depart="1843.20">
        <route edges="G2F2 F2E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3073" type="bg_passenger" depart="1843.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg3074" type="bg_passenger" depart="1844.40">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3075" type="bg_passenger" depart="1845.00">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3076" type="bg_passenger" depart="1845.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3077" type="bg_passenger" depart="1846.20">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3078" type="bg_passenger" depart="1846.80">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3079" type="bg_passenger" depart="1847.40">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3080" type="bg_passenger" depart="1848.00">
        <route edges="A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg3081" type="bg_passenger" depart="1848.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg3082" type="bg_passenger" depart="1849.20">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3083" type="bg_passenger" depart="1849.80">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3084" type="bg_passenger" depart="1850.40">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3085" type="bg_passenger" depart="1851.00">
        <route edges="E5F5 F5G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3086" type="bg_passenger" depart="1851.60">
        <route edges="G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3087" type="bg_passenger" depart="1852.20">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3088" type="bg_passenger" depart="1852.80">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg3089" type="bg_passenger" depart="1853.40">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3090" type="bg_passenger" depart="1854.00">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3091" type="bg_passenger" depart="1854.60">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3092" type="bg_passenger" depart="1855.20">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3093" type="bg_passenger" depart="1855.80">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg3094" type="bg_passenger" depart="1856.40">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3095" type="bg_passenger" depart="1857.00">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3096" type="bg_passenger" depart="1857.60">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg3097" type="bg_passenger" depart="1858.20">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3098" type="bg_passenger" depart="1858.80">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg3099" type="bg_passenger" depart="1859.40">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3100" type="bg_passenger" depart="1860.00">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3101" type="bg_passenger" depart="1860.60">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3102" type="bg_passenger" depart="1861.20">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3103" type="bg_passenger" depart="1861.80">
        <route edges="G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3104" type="bg_passenger" depart="1862.40">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg3105" type="bg_passenger" depart="1863.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3106" type="bg_passenger" depart="1863.60">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3107" type="bg_passenger" depart="1864.20">
        <route edges="E3F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3108" type="bg_passenger" depart="1864.80">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg3109" type="bg_passenger" depart="1865.40">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg3110" type="bg_passenger" depart="1866.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3111" type="bg_passenger" depart="1866.60">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3112" type="bg_passenger" depart="1867.20">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3113" type="bg_passenger" depart="1867.80">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3114" type="bg_passenger" depart="1868.40">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3115" type="bg_passenger" depart="1869.00">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3116" type="bg_passenger" depart="1869.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3117" type="bg_passenger" depart="1870.20">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg3118" type="bg_passenger" depart="1870.80">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg3119" type="bg_passenger" depart="1871.40">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3120" type="bg_passenger" depart="1872.00">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3121" type="bg_passenger" depart="1872.60">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3122" type="bg_passenger" depart="1873.20">
        <route edges="G0F0 F0E0 E0E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3123" type="bg_passenger" depart="1873.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3124" type="bg_passenger" depart="1874.40">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3125" type="bg_passenger" depart="1875.00">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg3126" type="bg_passenger" depart="1875.60">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3127" type="bg_passenger" depart="1876.20">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3128" type="bg_passenger" depart="1876.80">
        <route edges="C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3129" type="bg_passenger" depart="1877.40">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3130" type="bg_passenger" depart="1878.00">
        <route edges="C4C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3131" type="bg_passenger" depart="1878.60">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg3132" type="bg_passenger" depart="1879.20">
        <route edges="D4D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg3133" type="bg_passenger" depart="1879.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg3134" type="bg_passenger" depart="1880.40">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3135" type="bg_passenger" depart="1881.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg3136" type="bg_passenger" depart="1881.60">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3137" type="bg_passenger" depart="1882.20">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3138" type="bg_passenger" depart="1882.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3139" type="bg_passenger" depart="1883.40">
        <route edges="F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3140" type="bg_passenger" depart="1884.00">
        <route edges="F1F2 F2F3 F3E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3141" type="bg_passenger" depart="1884.60">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3142" type="bg_passenger" depart="1885.20">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3143" type="bg_passenger" depart="1885.80">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg3144" type="bg_passenger" depart="1886.40">
        <route edges="E3E4 E4F4 F4F3 F3F2 F2F1 F1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3145" type="bg_passenger" depart="1887.00">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg3146" type="bg_passenger" depart="1887.60">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3147" type="bg_passenger" depart="1888.20">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3148" type="bg_passenger" depart="1888.80">
        <route edges="B3C3 C3D3 D3E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg3149" type="bg_passenger" depart="1889.40">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3150" type="bg_passenger" depart="1890.00">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg3151" type="bg_passenger" depart="1890.60">
        <route edges="D3D2 D2D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3152" type="bg_passenger" depart="1891.20">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg3153" type="bg_passenger" depart="1891.80">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg3154" type="bg_passenger" depart="1892.40">
        <route edges="B6B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3155" type="bg_passenger" depart="1893.00">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg3156" type="bg_passenger" depart="1893.60">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg3157" type="bg_passenger" depart="1894.20">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg3158" type="bg_passenger" depart="1894.80">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3159" type="bg_passenger" depart="1895.40">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3160" type="bg_passenger" depart="1896.00">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3161" type="bg_passenger" depart="1896.60">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3162" type="bg_passenger" depart="1897.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg3163" type="bg_passenger" depart="1897.80">
        <route edges="F4G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3164" type="bg_passenger" depart="1898.40">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3165" type="bg_passenger" depart="1899.00">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3166" type="bg_passenger" depart="1899.60">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3167" type="bg_passenger" depart="1900.20">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3168" type="bg_passenger" depart="1900.80">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3169" type="bg_passenger" depart="1901.40">
        <route edges="G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3170" type="bg_passenger" depart="1902.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3171" type="bg_passenger" depart="1902.60">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3172" type="bg_passenger" depart="1903.20">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg3173" type="bg_passenger" depart="1903.80">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3174" type="bg_passenger" depart="1904.40">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg3175" type="bg_passenger" depart="1905.00">
        <route edges="C3D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg3176" type="bg_passenger" depart="1905.60">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg3177" type="bg_passenger" depart="1906.20">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3178" type="bg_passenger" depart="1906.80">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3179" type="bg_passenger" depart="1907.40">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3180" type="bg_passenger" depart="1908.00">
        <route edges="F4G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3181" type="bg_passenger" depart="1908.60">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg3182" type="bg_passenger" depart="1909.20">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3183" type="bg_passenger" depart="1909.80">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg3184" type="bg_passenger" depart="1910.40">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3185" type="bg_passenger" depart="1911.00">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg3186" type="bg_passenger" depart="1911.60">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3187" type="bg_passenger" depart="1912.20">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg3188" type="bg_passenger" depart="1912.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3189" type="bg_passenger" depart="1913.40">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3190" type="bg_passenger" depart="1914.00">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3191" type="bg_passenger" depart="1914.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg3192" type="bg_passenger" depart="1915.20">
        <route edges="G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3193" type="bg_passenger" depart="1915.80">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg3194" type="bg_passenger" depart="1916.40">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3195" type="bg_passenger" depart="1917.00">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3196" type="bg_passenger" depart="1917.60">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3197" type="bg_passenger" depart="1918.20">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3198" type="bg_passenger" depart="1918.80">
        <route edges="D5D4 D4C4 C4B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg3199" type="bg_passenger" depart="1919.40">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3200" type="bg_passenger" depart="1920.00">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3201" type="bg_passenger" depart="1920.60">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3202" type="bg_passenger" depart="1921.20">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3203" type="bg_passenger" depart="1921.80">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg3204" type="bg_passenger" depart="1922.40">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3205" type="bg_passenger" depart="1923.00">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3206" type="bg_passenger" depart="1923.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3207" type="bg_passenger" depart="1924.20">
        <route edges="A5B5 B5C5 C5C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3208" type="bg_passenger" depart="1924.80">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3209" type="bg_passenger" depart="1925.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg3210" type="bg_passenger" depart="1926.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3211" type="bg_passenger" depart="1926.60">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3212" type="bg_passenger" depart="1927.20">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3213" type="bg_passenger" depart="1927.80">
        <route edges="C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3214" type="bg_passenger" depart="1928.40">
        <route edges="C5C4 C4C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg3215" type="bg_passenger" depart="1929.00">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3216" type="bg_passenger" depart="1929.60">
        <route edges="D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg3217" type="bg_passenger" depart="1930.20">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3218" type="bg_passenger" depart="1930.80">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3219" type="bg_passenger" depart="1931.40">
        <route edges="C6C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3220" type="bg_passenger" depart="1932.00">
        <route edges="C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3221" type="bg_passenger" depart="1932.60">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3222" type="bg_passenger" depart="1933.20">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3223" type="bg_passenger" depart="1933.80">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg3224" type="bg_passenger" depart="1934.40">
        <route edges="G1G2 G2F2 F2E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3225" type="bg_passenger" depart="1935.00">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg3226" type="bg_passenger" depart="1935.60">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3227" type="bg_passenger" depart="1936.20">
        <route edges="A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3228" type="bg_passenger" depart="1936.80">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg3229" type="bg_passenger" depart="1937.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3230" type="bg_passenger" depart="1938.00">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3231" type="bg_passenger" depart="1938.60">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3232" type="bg_passenger" depart="1939.20">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3233" type="bg_passenger" depart="1939.80">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3234" type="bg_passenger" depart="1940.40">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3235" type="bg_passenger" depart="1941.00">
        <route edges="A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg3236" type="bg_passenger" depart="1941.60">
        <route edges="D4D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3237" type="bg_passenger" depart="1942.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg3238" type="bg_passenger" depart="1942.80">
        <route edges="G4F4 F4F3 F3F2 F2F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3239" type="bg_passenger" depart="1943.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3240" type="bg_passenger" depart="1944.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3241" type="bg_passenger" depart="1944.60">
        <route edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg3242" type="bg_passenger" depart="1945.20">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3243" type="bg_passenger" depart="1945.80">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3244" type="bg_passenger" depart="1946.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3245" type="bg_passenger" depart="1947.00">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3246" type="bg_passenger" depart="1947.60">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3247" type="bg_passenger" depart="1948.20">
        <route edges="D3E3 E3F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3248" type="bg_passenger" depart="1948.80">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3249" type="bg_passenger" depart="1949.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg3250" type="bg_passenger" depart="1950.00">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg3251" type="bg_passenger" depart="1950.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg3252" type="bg_passenger" depart="1951.20">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3253" type="bg_passenger" depart="1951.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg3254" type="bg_passenger" depart="1952.40">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3255" type="bg_passenger" depart="1953.00">
        <route edges="B6C6 C6C5 C5C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg3256" type="bg_passenger" depart="1953.60">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3257" type="bg_passenger" depart="1954.20">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3258" type="bg_passenger" depart="1954.80">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3259" type="bg_passenger" depart="1955.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg3260" type="bg_passenger" depart="1956.00">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3261" type="bg_passenger" depart="1956.60">
        <route edges="F4G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3262" type="bg_passenger" depart="1957.20">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg3263" type="bg_passenger" depart="1957.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3264" type="bg_passenger" depart="1958.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3265" type="bg_passenger" depart="1959.00">
        <route edges="G5F5 F5F4 F4F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg3266" type="bg_passenger" depart="1959.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3267" type="bg_passenger" depart="1960.20">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3268" type="bg_passenger" depart="1960.80">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3269" type="bg_passenger" depart="1961.40">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3270" type="bg_passenger" depart="1962.00">
        <route edges="D4D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg3271" type="bg_passenger" depart="1962.60">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3272" type="bg_passenger" depart="1963.20">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3273" type="bg_passenger" depart="1963.80">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg3274" type="bg_passenger" depart="1964.40">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg3275" type="bg_passenger" depart="1965.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg3276" type="bg_passenger" depart="1965.60">
        <route edges="C6C5 C5C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3277" type="bg_passenger" depart="1966.20">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3278" type="bg_passenger" depart="1966.80">
        <route edges="D2E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg3279" type="bg_passenger" depart="1967.40">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg3280" type="bg_passenger" depart="1968.00">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3281" type="bg_passenger" depart="1968.60">
        <route edges="C5B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3282" type="bg_passenger" depart="1969.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg3283" type="bg_passenger" depart="1969.80">
        <route edges="G1F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3284" type="bg_passenger" depart="1970.40">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3285" type="bg_passenger" depart="1971.00">
        <route edges="G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3286" type="bg_passenger" depart="1971.60">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3287" type="bg_passenger" depart="1972.20">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3288" type="bg_passenger" depart="1972.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3289" type="bg_passenger" depart="1973.40">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg3290" type="bg_passenger" depart="1974.00">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3291" type="bg_passenger" depart="1974.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg3292" type="bg_passenger" depart="1975.20">
        <route edges="F3G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3293" type="bg_passenger" depart="1975.80">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3294" type="bg_passenger" depart="1976.40">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3295" type="bg_passenger" depart="1977.00">
        <route edges="A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3296" type="bg_passenger" depart="1977.60">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3297" type="bg_passenger" depart="1978.20">
        <route edges="F5E5 E5D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3298" type="bg_passenger" depart="1978.80">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg3299" type="bg_passenger" depart="1979.40">
        <route edges="D5C5 C5B5 B5B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3300" type="bg_passenger" depart="1980.00">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3301" type="bg_passenger" depart="1980.60">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3302" type="bg_passenger" depart="1981.20">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg3303" type="bg_passenger" depart="1981.80">
        <route edges="F4G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg3304" type="bg_passenger" depart="1982.40">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3305" type="bg_passenger" depart="1983.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3306" type="bg_passenger" depart="1983.60">
        <route edges="E0D0 D0D1 D1D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg3307" type="bg_passenger" depart="1984.20">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3308" type="bg_passenger" depart="1984.80">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3309" type="bg_passenger" depart="1985.40">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3310" type="bg_passenger" depart="1986.00">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3311" type="bg_passenger" depart="1986.60">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3312" type="bg_passenger" depart="1987.20">
        <route edges="D1E1 E1F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3313" type="bg_passenger" depart="1987.80">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg3314" type="bg_passenger" depart="1988.40">
        <route edges="E4E3 E3E2 E2E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3315" type="bg_passenger" depart="1989.00">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3316" type="bg_passenger" depart="1989.60">
        <route edges="G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3317" type="bg_passenger" depart="1990.20">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg3318" type="bg_passenger" depart="1990.80">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3319" type="bg_passenger" depart="1991.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3320" type="bg_passenger" depart="1992.00">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg3321" type="bg_passenger" depart="1992.60">
        <route edges="D5D4 D4D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg3322" type="bg_passenger" depart="1993.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg3323" type="bg_passenger" depart="1993.80">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3324" type="bg_passenger" depart="1994.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3325" type="bg_passenger" depart="1995.00">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3326" type="bg_passenger" depart="1995.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3327" type="bg_passenger" depart="1996.20">
        <route edges="F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3328" type="bg_passenger" depart="1996.80">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3329" type="bg_passenger" depart="1997.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3330" type="bg_passenger" depart="1998.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3331" type="bg_passenger" depart="1998.60">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3332" type="bg_passenger" depart="1999.20">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3333" type="bg_passenger" depart="1999.80">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3334" type="bg_passenger" depart="2000.40">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3335" type="bg_passenger" depart="2001.00">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg3336" type="bg_passenger" depart="2001.60">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3337" type="bg_passenger" depart="2002.20">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3338" type="bg_passenger" depart="2002.80">
        <route edges="F3G3 G3G2 G2F2 F2E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3339" type="bg_passenger" depart="2003.40">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg3340" type="bg_passenger" depart="2004.00">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3341" type="bg_passenger" depart="2004.60">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3342" type="bg_passenger" depart="2005.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg3343" type="bg_passenger" depart="2005.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg3344" type="bg_passenger" depart="2006.40">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3345" type="bg_passenger" depart="2007.00">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3346" type="bg_passenger" depart="2007.60">
        <route edges="C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3347" type="bg_passenger" depart="2008.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg3348" type="bg_passenger" depart="2008.80">
        <route edges="F4F3 F3F2 F2F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3349" type="bg_passenger" depart="2009.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg3350" type="bg_passenger" depart="2010.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3351" type="bg_passenger" depart="2010.60">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3352" type="bg_passenger" depart="2011.20">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3353" type="bg_passenger" depart="2011.80">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3354" type="bg_passenger" depart="2012.40">
        <route edges="F4E4 E4D4 D4C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3355" type="bg_passenger" depart="2013.00">
        <route edges="D6E6 E6F6 F6F5 F5F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3356" type="bg_passenger" depart="2013.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg3357" type="bg_passenger" depart="2014.20">
        <route edges="G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3358" type="bg_passenger" depart="2014.80">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg3359" type="bg_passenger" depart="2015.40">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg3360" type="bg_passenger" depart="2016.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3361" type="bg_passenger" depart="2016.60">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3362" type="bg_passenger" depart="2017.20">
        <route edges="E0E1 E1E2 E2E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3363" type="bg_passenger" depart="2017.80">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg3364" type="bg_passenger" depart="2018.40">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3365" type="bg_passenger" depart="2019.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3366" type="bg_passenger" depart="2019.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3367" type="bg_passenger" depart="2020.20">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3368" type="bg_passenger" depart="2020.80">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg3369" type="bg_passenger" depart="2021.40">
        <route edges="B5B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg3370" type="bg_passenger" depart="2022.00">
        <route edges="C5C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3371" type="bg_passenger" depart="2022.60">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3372" type="bg_passenger" depart="2023.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg3373" type="bg_passenger" depart="2023.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3374" type="bg_passenger" depart="2024.40">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3375" type="bg_passenger" depart="2025.00">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3376" type="bg_passenger" depart="2025.60">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3377" type="bg_passenger" depart="2026.20">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3378" type="bg_passenger" depart="2026.80">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3379" type="bg_passenger" depart="2027.40">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3380" type="bg_passenger" depart="2028.00">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3381" type="bg_passenger" depart="2028.60">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3382" type="bg_passenger" depart="2029.20">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="bg3383" type="bg_passenger" depart="2029.80">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3384" type="bg_passenger" depart="2030.40">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3385" type="bg_passenger" depart="2031.00">
        <route edges="F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3386" type="bg_passenger" depart="2031.60">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3387" type="bg_passenger" depart="2032.20">
        <route edges="E4E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3388" type="bg_passenger" depart="2032.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg3389" type="bg_passenger" depart="2033.40">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3390" type="bg_passenger" depart="2034.00">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3391" type="bg_passenger" depart="2034.60">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3392" type="bg_passenger" depart="2035.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3393" type="bg_passenger" depart="2035.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3394" type="bg_passenger" depart="2036.40">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg3395" type="bg_passenger" depart="2037.00">
        <route edges="C6C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3396" type="bg_passenger" depart="2037.60">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3397" type="bg_passenger" depart="2038.20">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3398" type="bg_passenger" depart="2038.80">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg3399" type="bg_passenger" depart="2039.40">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3400" type="bg_passenger" depart="2040.00">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3401" type="bg_passenger" depart="2040.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3402" type="bg_passenger" depart="2041.20">
        <route edges="C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg3403" type="bg_passenger" depart="2041.80">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3404" type="bg_passenger" depart="2042.40">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3405" type="bg_passenger" depart="2043.00">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3406" type="bg_passenger" depart="2043.60">
        <route edges="D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3407" type="bg_passenger" depart="2044.20">
        <route edges="F3E3 E3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3408" type="bg_passenger" depart="2044.80">
        <route edges="A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3409" type="bg_passenger" depart="2045.40">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3410" type="bg_passenger" depart="2046.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3411" type="bg_passenger" depart="2046.60">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3412" type="bg_passenger" depart="2047.20">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3413" type="bg_passenger" depart="2047.80">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3414" type="bg_passenger" depart="2048.40">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3415" type="bg_passenger" depart="2049.00">
        <route edges="A5A4 A4A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg3416" type="bg_passenger" depart="2049.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3417" type="bg_passenger" depart="2050.20">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3418" type="bg_passenger" depart="2050.80">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3419" type="bg_passenger" depart="2051.40">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3420" type="bg_passenger" depart="2052.00">
        <route edges="E2D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3421" type="bg_passenger" depart="2052.60">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg3422" type="bg_passenger" depart="2053.20">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3423" type="bg_passenger" depart="2053.80">
        <route edges="C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3424" type="bg_passenger" depart="2054.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3425" type="bg_passenger" depart="2055.00">
        <route edges="G4F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3426" type="bg_passenger" depart="2055.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3427" type="bg_passenger" depart="2056.20">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3428" type="bg_passenger" depart="2056.80">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3429" type="bg_passenger" depart="2057.40">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3430" type="bg_passenger" depart="2058.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3431" type="bg_passenger" depart="2058.60">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3432" type="bg_passenger" depart="2059.20">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg3433" type="bg_passenger" depart="2059.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3434" type="bg_passenger" depart="2060.40">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3435" type="bg_passenger" depart="2061.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3436" type="bg_passenger" depart="2061.60">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg3437" type="bg_passenger" depart="2062.20">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3438" type="bg_passenger" depart="2062.80">
        <route edges="E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3439" type="bg_passenger" depart="2063.40">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3440" type="bg_passenger" depart="2064.00">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3441" type="bg_passenger" depart="2064.60">
        <route edges="C3D3 D3E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3442" type="bg_passenger" depart="2065.20">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3443" type="bg_passenger" depart="2065.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg3444" type="bg_passenger" depart="2066.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3445" type="bg_passenger" depart="2067.00">
        <route edges="F3F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3446" type="bg_passenger" depart="2067.60">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3447" type="bg_passenger" depart="2068.20">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3448" type="bg_passenger" depart="2068.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3449" type="bg_passenger" depart="2069.40">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3450" type="bg_passenger" depart="2070.00">
        <route edges="C4C5 C5C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3451" type="bg_passenger" depart="2070.60">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3452" type="bg_passenger" depart="2071.20">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3453" type="bg_passenger" depart="2071.80">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg3454" type="bg_passenger" depart="2072.40">
        <route edges="C5C4 C4C3 C3C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg3455" type="bg_passenger" depart="2073.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3456" type="bg_passenger" depart="2073.60">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg3457" type="bg_passenger" depart="2074.20">
        <route edges="G3F3 F3E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3458" type="bg_passenger" depart="2074.80">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3459" type="bg_passenger" depart="2075.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3460" type="bg_passenger" depart="2076.00">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg3461" type="bg_passenger" depart="2076.60">
        <route edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3462" type="bg_passenger" depart="2077.20">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg3463" type="bg_passenger" depart="2077.80">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3464" type="bg_passenger" depart="2078.40">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3465" type="bg_passenger" depart="2079.00">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg3466" type="bg_passenger" depart="2079.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3467" type="bg_passenger" depart="2080.20">
        <route edges="D4D3 D3C3 C3B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3468" type="bg_passenger" depart="2080.80">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3469" type="bg_passenger" depart="2081.40">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3470" type="bg_passenger" depart="2082.00">
        <route edges="D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3471" type="bg_passenger" depart="2082.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg3472" type="bg_passenger" depart="2083.20">
        <route edges="F5F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3473" type="bg_passenger" depart="2083.80">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3474" type="bg_passenger" depart="2084.40">
        <route edges="B4B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3475" type="bg_passenger" depart="2085.00">
        <route edges="C5C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3476" type="bg_passenger" depart="2085.60">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3477" type="bg_passenger" depart="2086.20">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg3478" type="bg_passenger" depart="2086.80">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3479" type="bg_passenger" depart="2087.40">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3480" type="bg_passenger" depart="2088.00">
        <route edges="B5A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5F5"/>
    </vehicle>
    <vehicle id="bg3481" type="bg_passenger" depart="2088.60">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3482" type="bg_passenger" depart="2089.20">
        <route edges="B6B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3483" type="bg_passenger" depart="2089.80">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3484" type="bg_passenger" depart="2090.40">
        <route edges="C3D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3485" type="bg_passenger" depart="2091.00">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3486" type="bg_passenger" depart="2091.60">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3487" type="bg_passenger" depart="2092.20">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg3488" type="bg_passenger" depart="2092.80">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3489" type="bg_passenger" depart="2093.40">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg3490" type="bg_passenger" depart="2094.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3491" type="bg_passenger" depart="2094.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3492" type="bg_passenger" depart="2095.20">
        <route edges="F5E5 E5D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3493" type="bg_passenger" depart="2095.80">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3494" type="bg_passenger" depart="2096.40">
        <route edges="C5B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3495" type="bg_passenger" depart="2097.00">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3496" type="bg_passenger" depart="2097.60">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg3497" type="bg_passenger" depart="2098.20">
        <route edges="F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg3498" type="bg_passenger" depart="2098.80">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3499" type="bg_passenger" depart="2099.40">
        <route edges="G5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3500" type="bg_passenger" depart="2100.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3501" type="bg_passenger" depart="2100.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3502" type="bg_passenger" depart="2101.20">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3503" type="bg_passenger" depart="2101.80">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3504" type="bg_passenger" depart="2102.40">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3505" type="bg_passenger" depart="2103.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3506" type="bg_passenger" depart="2103.60">
        <route edges="D0D1 D1D2 D2D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3507" type="bg_passenger" depart="2104.20">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3508" type="bg_passenger" depart="2104.80">
        <route edges="D6D5 D5D4 D4E4 E4F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3509" type="bg_passenger" depart="2105.40">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg3510" type="bg_passenger" depart="2106.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg3511" type="bg_passenger" depart="2106.60">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1E1"/>
    </vehicle>
    <vehicle id="bg3512" type="bg_passenger" depart="2107.20">
        <route edges="D4D5 D5D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3513" type="bg_passenger" depart="2107.80">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3514" type="bg_passenger" depart="2108.40">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3515" type="bg_passenger" depart="2109.00">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg3516" type="bg_passenger" depart="2109.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg3517" type="bg_passenger" depart="2110.20">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3518" type="bg_passenger" depart="2110.80">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3519" type="bg_passenger" depart="2111.40">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg3520" type="bg_passenger" depart="2112.00">
        <route edges="G4F4 F4E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3521" type="bg_passenger" depart="2112.60">
        <route edges="F2E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3522" type="bg_passenger" depart="2113.20">
        <route edges="A4A5 A5B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3523" type="bg_passenger" depart="2113.80">
        <route edges="B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3524" type="bg_passenger" depart="2114.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3525" type="bg_passenger" depart="2115.00">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3526" type="bg_passenger" depart="2115.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg3527" type="bg_passenger" depart="2116.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3528" type="bg_passenger" depart="2116.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg3529" type="bg_passenger" depart="2117.40">
        <route edges="D2D3 D3E3 E3F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3530" type="bg_passenger" depart="2118.00">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3531" type="bg_passenger" depart="2118.60">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg3532" type="bg_passenger" depart="2119.20">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3533" type="bg_passenger" depart="2119.80">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg3534" type="bg_passenger" depart="2120.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3535" type="bg_passenger" depart="2121.00">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3536" type="bg_passenger" depart="2121.60">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3537" type="bg_passenger" depart="2122.20">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg3538" type="bg_passenger" depart="2122.80">
        <route edges="E3E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3539" type="bg_passenger" depart="2123.40">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3540" type="bg_passenger" depart="2124.00">
        <route edges="D5D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg3541" type="bg_passenger" depart="2124.60">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3542" type="bg_passenger" depart="2125.20">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg3543" type="bg_passenger" depart="2125.80">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg3544" type="bg_passenger" depart="2126.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3545" type="bg_passenger" depart="2127.00">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3546" type="bg_passenger" depart="2127.60">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3547" type="bg_passenger" depart="2128.20">
        <route edges="E2F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg3548" type="bg_passenger" depart="2128.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3549" type="bg_passenger" depart="2129.40">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg3550" type="bg_passenger" depart="2130.00">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3551" type="bg_passenger" depart="2130.60">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3552" type="bg_passenger" depart="2131.20">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3553" type="bg_passenger" depart="2131.80">
        <route edges="D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg3554" type="bg_passenger" depart="2132.40">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3555" type="bg_passenger" depart="2133.00">
        <route edges="C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg3556" type="bg_passenger" depart="2133.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg3557" type="bg_passenger" depart="2134.20">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg3558" type="bg_passenger" depart="2134.80">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3559" type="bg_passenger" depart="2135.40">
        <route edges="C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3560" type="bg_passenger" depart="2136.00">
        <route edges="E1E0 E0F0 F0G0 G0G1 G1G2 G2G3"/>
    </vehicle>
    <vehicle id="bg3561" type="bg_passenger" depart="2136.60">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3562" type="bg_passenger" depart="2137.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg3563" type="bg_passenger" depart="2137.80">
        <route edges="F5F4 F4F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3564" type="bg_passenger" depart="2138.40">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg3565" type="bg_passenger" depart="2139.00">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3566" type="bg_passenger" depart="2139.60">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg3567" type="bg_passenger" depart="2140.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3568" type="bg_passenger" depart="2140.80">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3569" type="bg_passenger" depart="2141.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3570" type="bg_passenger" depart="2142.00">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg3571" type="bg_passenger" depart="2142.60">
        <route edges="E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3572" type="bg_passenger" depart="2143.20">
        <route edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3573" type="bg_passenger" depart="2143.80">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg3574" type="bg_passenger" depart="2144.40">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3575" type="bg_passenger" depart="2145.00">
        <route edges="F1F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg3576" type="bg_passenger" depart="2145.60">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3577" type="bg_passenger" depart="2146.20">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3578" type="bg_passenger" depart="2146.80">
        <route edges="D2D3 D3D4 D4D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3579" type="bg_passenger" depart="2147.40">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg3580" type="bg_passenger" depart="2148.00">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3581" type="bg_passenger" depart="2148.60">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3582" type="bg_passenger" depart="2149.20">
        <route edges="G1F1 F1E1 E1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3583" type="bg_passenger" depart="2149.80">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg3584" type="bg_passenger" depart="2150.40">
        <route edges="A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3585" type="bg_passenger" depart="2151.00">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3586" type="bg_passenger" depart="2151.60">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg3587" type="bg_passenger" depart="2152.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg3588" type="bg_passenger" depart="2152.80">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3589" type="bg_passenger" depart="2153.40">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3590" type="bg_passenger" depart="2154.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3591" type="bg_passenger" depart="2154.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3592" type="bg_passenger" depart="2155.20">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3593" type="bg_passenger" depart="2155.80">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3594" type="bg_passenger" depart="2156.40">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3"/>
    </vehicle>
    <vehicle id="bg3595" type="bg_passenger" depart="2157.00">
        <route edges="G3G4 G4F4 F4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg3596" type="bg_passenger" depart="2157.60">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3597" type="bg_passenger" depart="2158.20">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3598" type="bg_passenger" depart="2158.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3599" type="bg_passenger" depart="2159.40">
        <route edges="D1E1 E1F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3600" type="bg_passenger" depart="2160.00">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg3601" type="bg_passenger" depart="2160.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3"/>
    </vehicle>
    <vehicle id="bg3602" type="bg_passenger" depart="2161.20">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3603" type="bg_passenger" depart="2161.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg3604" type="bg_passenger" depart="2162.40">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg3605" type="bg_passenger" depart="2163.00">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3606" type="bg_passenger" depart="2163.60">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3607" type="bg_passenger" depart="2164.20">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg3608" type="bg_passenger" depart="2164.80">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3609" type="bg_passenger" depart="2165.40">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg3610" type="bg_passenger" depart="2166.00">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3611" type="bg_passenger" depart="2166.60">
        <route edges="A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3612" type="bg_passenger" depart="2167.20">
        <route edges="A5B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3613" type="bg_passenger" depart="2167.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3614" type="bg_passenger" depart="2168.40">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3615" type="bg_passenger" depart="2169.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4"/>
    </vehicle>
    <vehicle id="bg3616" type="bg_passenger" depart="2169.60">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3617" type="bg_passenger" depart="2170.20">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg3618" type="bg_passenger" depart="2170.80">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3619" type="bg_passenger" depart="2171.40">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3620" type="bg_passenger" depart="2172.00">
        <route edges="E4D4 D4C4 C4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3621" type="bg_passenger" depart="2172.60">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg3622" type="bg_passenger" depart="2173.20">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg3623" type="bg_passenger" depart="2173.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3624" type="bg_passenger" depart="2174.40">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3625" type="bg_passenger" depart="2175.00">
        <route edges="D6C6 C6C5 C5C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3626" type="bg_passenger" depart="2175.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg3627" type="bg_passenger" depart="2176.20">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3628" type="bg_passenger" depart="2176.80">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3629" type="bg_passenger" depart="2177.40">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3630" type="bg_passenger" depart="2178.00">
        <route edges="F5G5 G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3631" type="bg_passenger" depart="2178.60">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3632" type="bg_passenger" depart="2179.20">
        <route edges="E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3633" type="bg_passenger" depart="2179.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3634" type="bg_passenger" depart="2180.40">
        <route edges="E1E2 E2E3 E3E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg3635" type="bg_passenger" depart="2181.00">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg3636" type="bg_passenger" depart="2181.60">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3637" type="bg_passenger" depart="2182.20">
        <route edges="C5C4 C4D4 D4E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg3638" type="bg_passenger" depart="2182.80">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg3639" type="bg_passenger" depart="2183.40">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3640" type="bg_passenger" depart="2184.00">
        <route edges="F6G6 G6G5 G5G4 G4F4 F4E4 E4D4"/>
    </vehicle>
    <vehicle id="bg3641" type="bg_passenger" depart="2184.60">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3642" type="bg_passenger" depart="2185.20">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3643" type="bg_passenger" depart="2185.80">
        <route edges="C4C3 C3D3 D3E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg3644" type="bg_passenger" depart="2186.40">
        <route edges="E5D5 D5C5 C5B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3645" type="bg_passenger" depart="2187.00">
        <route edges="E5E4 E4E3 E3E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg3646" type="bg_passenger" depart="2187.60">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3647" type="bg_passenger" depart="2188.20">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3648" type="bg_passenger" depart="2188.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3649" type="bg_passenger" depart="2189.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3650" type="bg_passenger" depart="2190.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3651" type="bg_passenger" depart="2190.60">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg3652" type="bg_passenger" depart="2191.20">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg3653" type="bg_passenger" depart="2191.80">
        <route edges="E0F0 F0F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3654" type="bg_passenger" depart="2192.40">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3655" type="bg_passenger" depart="2193.00">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg3656" type="bg_passenger" depart="2193.60">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg3657" type="bg_passenger" depart="2194.20">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg3658" type="bg_passenger" depart="2194.80">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg3659" type="bg_passenger" depart="2195.40">
        <route edges="D4D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3660" type="bg_passenger" depart="2196.00">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg3661" type="bg_passenger" depart="2196.60">
        <route edges="E2D2 D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg3662" type="bg_passenger" depart="2197.20">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3663" type="bg_passenger" depart="2197.80">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3664" type="bg_passenger" depart="2198.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg3665" type="bg_passenger" depart="2199.00">
        <route edges="E4D4 D4C4 C4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3666" type="bg_passenger" depart="2199.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3667" type="bg_passenger" depart="2200.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg3668" type="bg_passenger" depart="2200.80">
        <route edges="F3E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3669" type="bg_passenger" depart="2201.40">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3670" type="bg_passenger" depart="2202.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3671" type="bg_passenger" depart="2202.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg3672" type="bg_passenger" depart="2203.20">
        <route edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3673" type="bg_passenger" depart="2203.80">
        <route edges="D5D4 D4D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg3674" type="bg_passenger" depart="2204.40">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3675" type="bg_passenger" depart="2205.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg3676" type="bg_passenger" depart="2205.60">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3677" type="bg_passenger" depart="2206.20">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg3678" type="bg_passenger" depart="2206.80">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg3679" type="bg_passenger" depart="2207.40">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3680" type="bg_passenger" depart="2208.00">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg3681" type="bg_passenger" depart="2208.60">
        <route edges="A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3682" type="bg_passenger" depart="2209.20">
        <route edges="A5B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg3683" type="bg_passenger" depart="2209.80">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3684" type="bg_passenger" depart="2210.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3685" type="bg_passenger" depart="2211.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg3686" type="bg_passenger" depart="2211.60">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1F1"/>
    </vehicle>
    <vehicle id="bg3687" type="bg_passenger" depart="2212.20">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg3688" type="bg_passenger" depart="2212.80">
        <route edges="D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3689" type="bg_passenger" depart="2213.40">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3690" type="bg_passenger" depart="2214.00">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg3691" type="bg_passenger" depart="2214.60">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3692" type="bg_passenger" depart="2215.20">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3693" type="bg_passenger" depart="2215.80">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3694" type="bg_passenger" depart="2216.40">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg3695" type="bg_passenger" depart="2217.00">
        <route edges="G3F3 F3E3 E3D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg3696" type="bg_passenger" depart="2217.60">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3697" type="bg_passenger" depart="2218.20">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg3698" type="bg_passenger" depart="2218.80">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg3699" type="bg_passenger" depart="2219.40">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3700" type="bg_passenger" depart="2220.00">
        <route edges="C1C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3701" type="bg_passenger" depart="2220.60">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg3702" type="bg_passenger" depart="2221.20">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg3703" type="bg_passenger" depart="2221.80">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3704" type="bg_passenger" depart="2222.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5B5"/>
    </vehicle>
    <vehicle id="bg3705" type="bg_passenger" depart="2223.00">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg3706" type="bg_passenger" depart="2223.60">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3707" type="bg_passenger" depart="2224.20">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg3708" type="bg_passenger" depart="2224.80">
        <route edges="D4D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3709" type="bg_passenger" depart="2225.40">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3710" type="bg_passenger" depart="2226.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3711" type="bg_passenger" depart="2226.60">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3712" type="bg_passenger" depart="2227.20">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg3713" type="bg_passenger" depart="2227.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg3714" type="bg_passenger" depart="2228.40">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3715" type="bg_passenger" depart="2229.00">
        <route edges="G3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3716" type="bg_passenger" depart="2229.60">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg3717" type="bg_passenger" depart="2230.20">
        <route edges="G2G3 G3F3 F3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3718" type="bg_passenger" depart="2230.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg3719" type="bg_passenger" depart="2231.40">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3720" type="bg_passenger" depart="2232.00">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg3721" type="bg_passenger" depart="2232.60">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3722" type="bg_passenger" depart="2233.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3723" type="bg_passenger" depart="2233.80">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3724" type="bg_passenger" depart="2234.40">
        <route edges="F4F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3725" type="bg_passenger" depart="2235.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3726" type="bg_passenger" depart="2235.60">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3727" type="bg_passenger" depart="2236.20">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3728" type="bg_passenger" depart="2236.80">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg3729" type="bg_passenger" depart="2237.40">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg3730" type="bg_passenger" depart="2238.00">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3731" type="bg_passenger" depart="2238.60">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3732" type="bg_passenger" depart="2239.20">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3733" type="bg_passenger" depart="2239.80">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg3734" type="bg_passenger" depart="2240.40">
        <route edges="D5D4 D4D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3735" type="bg_passenger" depart="2241.00">
        <route edges="D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3736" type="bg_passenger" depart="2241.60">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3737" type="bg_passenger" depart="2242.20">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg3738" type="bg_passenger" depart="2242.80">
        <route edges="F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3739" type="bg_passenger" depart="2243.40">
        <route edges="G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3740" type="bg_passenger" depart="2244.00">
        <route edges="B4B3 B3C3 C3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg3741" type="bg_passenger" depart="2244.60">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3742" type="bg_passenger" depart="2245.20">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg3743" type="bg_passenger" depart="2245.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3744" type="bg_passenger" depart="2246.40">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg3745" type="bg_passenger" depart="2247.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg3746" type="bg_passenger" depart="2247.60">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3747" type="bg_passenger" depart="2248.20">
        <route edges="E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3748" type="bg_passenger" depart="2248.80">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg3749" type="bg_passenger" depart="2249.40">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3750" type="bg_passenger" depart="2250.00">
        <route edges="E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3751" type="bg_passenger" depart="2250.60">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3752" type="bg_passenger" depart="2251.20">
        <route edges="D1D2 D2D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg3753" type="bg_passenger" depart="2251.80">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg3754" type="bg_passenger" depart="2252.40">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3755" type="bg_passenger" depart="2253.00">
        <route edges="D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg3756" type="bg_passenger" depart="2253.60">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3757" type="bg_passenger" depart="2254.20">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3758" type="bg_passenger" depart="2254.80">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3759" type="bg_passenger" depart="2255.40">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg3760" type="bg_passenger" depart="2256.00">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3761" type="bg_passenger" depart="2256.60">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3762" type="bg_passenger" depart="2257.20">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3763" type="bg_passenger" depart="2257.80">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3764" type="bg_passenger" depart="2258.40">
        <route edges="E6D6 D6C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg3765" type="bg_passenger" depart="2259.00">
        <route edges="G3F3 F3E3 E3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3766" type="bg_passenger" depart="2259.60">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg3767" type="bg_passenger" depart="2260.20">
        <route edges="D2D3 D3E3 E3F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3768" type="bg_passenger" depart="2260.80">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3769" type="bg_passenger" depart="2261.40">
        <route edges="C3C2 C2C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg3770" type="bg_passenger" depart="2262.00">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg3771" type="bg_passenger" depart="2262.60">
        <route edges="E3D3 D3D4 D4D5 D5D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3772" type="bg_passenger" depart="2263.20">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg3773" type="bg_passenger" depart="2263.80">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg3774" type="bg_passenger" depart="2264.40">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg3775" type="bg_passenger" depart="2265.00">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg3776" type="bg_passenger" depart="2265.60">
        <route edges="G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3777" type="bg_passenger" depart="2266.20">
        <route edges="G1F1 F1E1 E1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3778" type="bg_passenger" depart="2266.80">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3779" type="bg_passenger" depart="2267.40">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3780" type="bg_passenger" depart="2268.00">
        <route edges="G2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3781" type="bg_passenger" depart="2268.60">
        <route edges="D2D1 D1D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3782" type="bg_passenger" depart="2269.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg3783" type="bg_passenger" depart="2269.80">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg3784" type="bg_passenger" depart="2270.40">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg3785" type="bg_passenger" depart="2271.00">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3786" type="bg_passenger" depart="2271.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3787" type="bg_passenger" depart="2272.20">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg3788" type="bg_passenger" depart="2272.80">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3789" type="bg_passenger" depart="2273.40">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg3790" type="bg_passenger" depart="2274.00">
        <route edges="C4C5 C5B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3791" type="bg_passenger" depart="2274.60">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3792" type="bg_passenger" depart="2275.20">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3793" type="bg_passenger" depart="2275.80">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3794" type="bg_passenger" depart="2276.40">
        <route edges="E3D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg3795" type="bg_passenger" depart="2277.00">
        <route edges="A5B5 B5C5 C5D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3796" type="bg_passenger" depart="2277.60">
        <route edges="G1F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg3797" type="bg_passenger" depart="2278.20">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3798" type="bg_passenger" depart="2278.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg3799" type="bg_passenger" depart="2279.40">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3800" type="bg_passenger" depart="2280.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3801" type="bg_passenger" depart="2280.60">
        <route edges="E4D4 D4C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3802" type="bg_passenger" depart="2281.20">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3803" type="bg_passenger" depart="2281.80">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3804" type="bg_passenger" depart="2282.40">
        <route edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3805" type="bg_passenger" depart="2283.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg3806" type="bg_passenger" depart="2283.60">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3807" type="bg_passenger" depart="2284.20">
        <route edges="G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg3808" type="bg_passenger" depart="2284.80">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3809" type="bg_passenger" depart="2285.40">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg3810" type="bg_passenger" depart="2286.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3811" type="bg_passenger" depart="2286.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3812" type="bg_passenger" depart="2287.20">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3813" type="bg_passenger" depart="2287.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg3814" type="bg_passenger" depart="2288.40">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3815" type="bg_passenger" depart="2289.00">
        <route edges="G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3816" type="bg_passenger" depart="2289.60">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg3817" type="bg_passenger" depart="2290.20">
        <route edges="A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg3818" type="bg_passenger" depart="2290.80">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg3819" type="bg_passenger" depart="2291.40">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3820" type="bg_passenger" depart="2292.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3821" type="bg_passenger" depart="2292.60">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg3822" type="bg_passenger" depart="2293.20">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg3823" type="bg_passenger" depart="2293.80">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3824" type="bg_passenger" depart="2294.40">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3825" type="bg_passenger" depart="2295.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg3826" type="bg_passenger" depart="2295.60">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg3827" type="bg_passenger" depart="2296.20">
        <route edges="E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3828" type="bg_passenger" depart="2296.80">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg3829" type="bg_passenger" depart="2297.40">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3830" type="bg_passenger" depart="2298.00">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3831" type="bg_passenger" depart="2298.60">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3832" type="bg_passenger" depart="2299.20">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3833" type="bg_passenger" depart="2299.80">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg3834" type="bg_passenger" depart="2300.40">
        <route edges="F5G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3835" type="bg_passenger" depart="2301.00">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3836" type="bg_passenger" depart="2301.60">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg3837" type="bg_passenger" depart="2302.20">
        <route edges="E5E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg3838" type="bg_passenger" depart="2302.80">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg3839" type="bg_passenger" depart="2303.40">
        <route edges="G5G6 G6F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3840" type="bg_passenger" depart="2304.00">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3841" type="bg_passenger" depart="2304.60">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg3842" type="bg_passenger" depart="2305.20">
        <route edges="A2B2 B2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg3843" type="bg_passenger" depart="2305.80">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3844" type="bg_passenger" depart="2306.40">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3845" type="bg_passenger" depart="2307.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3846" type="bg_passenger" depart="2307.60">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3847" type="bg_passenger" depart="2308.20">
        <route edges="C5D5 D5E5 E5F5 F5G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3848" type="bg_passenger" depart="2308.80">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg3849" type="bg_passenger" depart="2309.40">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3850" type="bg_passenger" depart="2310.00">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3851" type="bg_passenger" depart="2310.60">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3852" type="bg_passenger" depart="2311.20">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg3853" type="bg_passenger" depart="2311.80">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3854" type="bg_passenger" depart="2312.40">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3855" type="bg_passenger" depart="2313.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg3856" type="bg_passenger" depart="2313.60">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3857" type="bg_passenger" depart="2314.20">
        <route edges="C5C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3858" type="bg_passenger" depart="2314.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3859" type="bg_passenger" depart="2315.40">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg3860" type="bg_passenger" depart="2316.00">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg3861" type="bg_passenger" depart="2316.60">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3862" type="bg_passenger" depart="2317.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg3863" type="bg_passenger" depart="2317.80">
        <route edges="F4E4 E4E3 E3E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg3864" type="bg_passenger" depart="2318.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg3865" type="bg_passenger" depart="2319.00">
        <route edges="A4A5 A5B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg3866" type="bg_passenger" depart="2319.60">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3867" type="bg_passenger" depart="2320.20">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3868" type="bg_passenger" depart="2320.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg3869" type="bg_passenger" depart="2321.40">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg3870" type="bg_passenger" depart="2322.00">
        <route edges="C6D6 D6D5 D5D4 D4D3"/>
    </vehicle>
    <vehicle id="bg3871" type="bg_passenger" depart="2322.60">
        <route edges="G0F0 F0E0 E0E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3872" type="bg_passenger" depart="2323.20">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3873" type="bg_passenger" depart="2323.80">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg3874" type="bg_passenger" depart="2324.40">
        <route edges="D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg3875" type="bg_passenger" depart="2325.00">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3876" type="bg_passenger" depart="2325.60">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg3877" type="bg_passenger" depart="2326.20">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg3878" type="bg_passenger" depart="2326.80">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg3879" type="bg_passenger" depart="2327.40">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg3880" type="bg_passenger" depart="2328.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg3881" type="bg_passenger" depart="2328.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3882" type="bg_passenger" depart="2329.20">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg3883" type="bg_passenger" depart="2329.80">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3884" type="bg_passenger" depart="2330.40">
        <route edges="B1C1 C1D1 D1E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg3885" type="bg_passenger" depart="2331.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3886" type="bg_passenger" depart="2331.60">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg3887" type="bg_passenger" depart="2332.20">
        <route edges="G4G3 G3F3 F3E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg3888" type="bg_passenger" depart="2332.80">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg3889" type="bg_passenger" depart="2333.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3890" type="bg_passenger" depart="2334.00">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg3891" type="bg_passenger" depart="2334.60">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3892" type="bg_passenger" depart="2335.20">
        <route edges="E3E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg3893" type="bg_passenger" depart="2335.80">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3894" type="bg_passenger" depart="2336.40">
        <route edges="D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3895" type="bg_passenger" depart="2337.00">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3896" type="bg_passenger" depart="2337.60">
        <route edges="D2C2 C2B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg3897" type="bg_passenger" depart="2338.20">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg3898" type="bg_passenger" depart="2338.80">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg3899" type="bg_passenger" depart="2339.40">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg3900" type="bg_passenger" depart="2340.00">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg3901" type="bg_passenger" depart="2340.60">
        <route edges="A3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg3902" type="bg_passenger" depart="2341.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg3903" type="bg_passenger" depart="2341.80">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3904" type="bg_passenger" depart="2342.40">
        <route edges="D4E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3905" type="bg_passenger" depart="2343.00">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3906" type="bg_passenger" depart="2343.60">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg3907" type="bg_passenger" depart="2344.20">
        <route edges="F5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3908" type="bg_passenger" depart="2344.80">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg3909" type="bg_passenger" depart="2345.40">
        <route edges="C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg3910" type="bg_passenger" depart="2346.00">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg3911" type="bg_passenger" depart="2346.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg3912" type="bg_passenger" depart="2347.20">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg3913" type="bg_passenger" depart="2347.80">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3914" type="bg_passenger" depart="2348.40">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3915" type="bg_passenger" depart="2349.00">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg3916" type="bg_passenger" depart="2349.60">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3917" type="bg_passenger" depart="2350.20">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg3918" type="bg_passenger" depart="2350.80">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg3919" type="bg_passenger" depart="2351.40">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg3920" type="bg_passenger" depart="2352.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3921" type="bg_passenger" depart="2352.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg3922" type="bg_passenger" depart="2353.20">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg3923" type="bg_passenger" depart="2353.80">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg3924" type="bg_passenger" depart="2354.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg3925" type="bg_passenger" depart="2355.00">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg3926" type="bg_passenger" depart="2355.60">
        <route edges="C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg3927" type="bg_passenger" depart="2356.20">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg3928" type="bg_passenger" depart="2356.80">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg3929" type="bg_passenger" depart="2357.40">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg3930" type="bg_passenger" depart="2358.00">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg3931" type="bg_passenger" depart="2358.60">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg3932" type="bg_passenger" depart="2359.20">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg3933" type="bg_passenger" depart="2359.80">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg3934" type="bg_passenger" depart="2360.40">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg3935" type="bg_passenger" depart="2361.00">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg3936" type="bg_passenger" depart="2361.60">
        <route edges="D3D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg3937" type="bg_passenger" depart="2362.20">
        <route edges="E2D2 D2D3 D3D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg3938" type="bg_passenger" depart="2362.80">
        <route edges="C4C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg3939" type="bg_passenger" depart="2363.40">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3940" type="bg_passenger" depart="2364.00">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg3941" type="bg_passenger" depart="2364.60">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg3942" type="bg_passenger" depart="2365.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3943" type="bg_passenger" depart="2365.80">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg3944" type="bg_passenger" depart="2366.40">
        <route edges="D6D5 D5D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg3945" type="bg_passenger" depart="2367.00">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3946" type="bg_passenger" depart="2367.60">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2G2"/>
    </vehicle>
    <vehicle id="bg3947" type="bg_passenger" depart="2368.20">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3948" type="bg_passenger" depart="2368.80">
        <route edges="D3C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3949" type="bg_passenger" depart="2369.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg3950" type="bg_passenger" depart="2370.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3951" type="bg_passenger" depart="2370.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3952" type="bg_passenger" depart="2371.20">
        <route edges="B2B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3953" type="bg_passenger" depart="2371.80">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3954" type="bg_passenger" depart="2372.40">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg3955" type="bg_passenger" depart="2373.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3956" type="bg_passenger" depart="2373.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg3957" type="bg_passenger" depart="2374.20">
        <route edges="E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg3958" type="bg_passenger" depart="2374.80">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3959" type="bg_passenger" depart="2375.40">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg3960" type="bg_passenger" depart="2376.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg3961" type="bg_passenger" depart="2376.60">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg3962" type="bg_passenger" depart="2377.20">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg3963" type="bg_passenger" depart="2377.80">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg3964" type="bg_passenger" depart="2378.40">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg3965" type="bg_passenger" depart="2379.00">
        <route edges="A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg3966" type="bg_passenger" depart="2379.60">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg3967" type="bg_passenger" depart="2380.20">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg3968" type="bg_passenger" depart="2380.80">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg3969" type="bg_passenger" depart="2381.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg3970" type="bg_passenger" depart="2382.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg3971" type="bg_passenger" depart="2382.60">
        <route edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg3972" type="bg_passenger" depart="2383.20">
        <route edges="D6D5 D5D4 D4D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg3973" type="bg_passenger" depart="2383.80">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg3974" type="bg_passenger" depart="2384.40">
        <route edges="F2E2 E2D2 D2D3 D3D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg3975" type="bg_passenger" depart="2385.00">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg3976" type="bg_passenger" depart="2385.60">
        <route edges="E6E5 E5E4 E4E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg3977" type="bg_passenger" depart="2386.20">
        <route edges="E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg3978" type="bg_passenger" depart="2386.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg3979" type="bg_passenger" depart="2387.40">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg3980" type="bg_passenger" depart="2388.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg3981" type="bg_passenger" depart="2388.60">
        <route edges="A5B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg3982" type="bg_passenger" depart="2389.20">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg3983" type="bg_passenger" depart="2389.80">
        <route edges="B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg3984" type="bg_passenger" depart="2390.40">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg3985" type="bg_passenger" depart="2391.00">
        <route edges="F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg3986" type="bg_passenger" depart="2391.60">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg3987" type="bg_passenger" depart="2392.20">
        <route edges="D4D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg3988" type="bg_passenger" depart="2392.80">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg3989" type="bg_passenger" depart="2393.40">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg3990" type="bg_passenger" depart="2394.00">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg3991" type="bg_passenger" depart="2394.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg3992" type="bg_passenger" depart="2395.20">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg3993" type="bg_passenger" depart="2395.80">
        <route edges="E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg3994" type="bg_passenger" depart="2396.40">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg3995" type="bg_passenger" depart="2397.00">
        <route edges="F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg3996" type="bg_passenger" depart="2397.60">
        <route edges="G3G4 G4F4 F4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg3997" type="bg_passenger" depart="2398.20">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg3998" type="bg_passenger" depart="2398.80">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg3999" type="bg_passenger" depart="2399.40">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4000" type="bg_passenger" depart="2400.00">
        <route edges="B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg4001" type="bg_passenger" depart="2400.60">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg4002" type="bg_passenger" depart="2401.20">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4003" type="bg_passenger" depart="2401.80">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4"/>
    </vehicle>
    <vehicle id="bg4004" type="bg_passenger" depart="2402.40">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4005" type="bg_passenger" depart="2403.00">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4006" type="bg_passenger" depart="2403.60">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4007" type="bg_passenger" depart="2404.20">
        <route edges="E1E2 E2E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg4008" type="bg_passenger" depart="2404.80">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4009" type="bg_passenger" depart="2405.40">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4010" type="bg_passenger" depart="2406.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4011" type="bg_passenger" depart="2406.60">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg4012" type="bg_passenger" depart="2407.20">
        <route edges="E0E1 E1E2 E2E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4013" type="bg_passenger" depart="2407.80">
        <route edges="E4E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4014" type="bg_passenger" depart="2408.40">
        <route edges="F4E4 E4D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4015" type="bg_passenger" depart="2409.00">
        <route edges="B3B2 B2A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg4016" type="bg_passenger" depart="2409.60">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg4017" type="bg_passenger" depart="2410.20">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4018" type="bg_passenger" depart="2410.80">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4019" type="bg_passenger" depart="2411.40">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4020" type="bg_passenger" depart="2412.00">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4021" type="bg_passenger" depart="2412.60">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4022" type="bg_passenger" depart="2413.20">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4023" type="bg_passenger" depart="2413.80">
        <route edges="E6F6 F6F5 F5E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4024" type="bg_passenger" depart="2414.40">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg4025" type="bg_passenger" depart="2415.00">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4026" type="bg_passenger" depart="2415.60">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4027" type="bg_passenger" depart="2416.20">
        <route edges="F3E3 E3D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4028" type="bg_passenger" depart="2416.80">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4029" type="bg_passenger" depart="2417.40">
        <route edges="F5F6 F6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg4030" type="bg_passenger" depart="2418.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4031" type="bg_passenger" depart="2418.60">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4032" type="bg_passenger" depart="2419.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4033" type="bg_passenger" depart="2419.80">
        <route edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg4034" type="bg_passenger" depart="2420.40">
        <route edges="D3D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4035" type="bg_passenger" depart="2421.00">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4036" type="bg_passenger" depart="2421.60">
        <route edges="F4E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4037" type="bg_passenger" depart="2422.20">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4038" type="bg_passenger" depart="2422.80">
        <route edges="E6E5 E5E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg4039" type="bg_passenger" depart="2423.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4040" type="bg_passenger" depart="2424.00">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg4041" type="bg_passenger" depart="2424.60">
        <route edges="E2D2 D2D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4042" type="bg_passenger" depart="2425.20">
        <route edges="A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4043" type="bg_passenger" depart="2425.80">
        <route edges="E3E4 E4E5 E5E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4044" type="bg_passenger" depart="2426.40">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4045" type="bg_passenger" depart="2427.00">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4046" type="bg_passenger" depart="2427.60">
        <route edges="D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4047" type="bg_passenger" depart="2428.20">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4048" type="bg_passenger" depart="2428.80">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4049" type="bg_passenger" depart="2429.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4050" type="bg_passenger" depart="2430.00">
        <route edges="B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4051" type="bg_passenger" depart="2430.60">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4052" type="bg_passenger" depart="2431.20">
        <route edges="G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4053" type="bg_passenger" depart="2431.80">
        <route edges="C4C3 C3D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4054" type="bg_passenger" depart="2432.40">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4055" type="bg_passenger" depart="2433.00">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg4056" type="bg_passenger" depart="2433.60">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4057" type="bg_passenger" depart="2434.20">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg4058" type="bg_passenger" depart="2434.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4059" type="bg_passenger" depart="2435.40">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg4060" type="bg_passenger" depart="2436.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg4061" type="bg_passenger" depart="2436.60">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4062" type="bg_passenger" depart="2437.20">
        <route edges="D5D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4063" type="bg_passenger" depart="2437.80">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4064" type="bg_passenger" depart="2438.40">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg4065" type="bg_passenger" depart="2439.00">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4066" type="bg_passenger" depart="2439.60">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4067" type="bg_passenger" depart="2440.20">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4068" type="bg_passenger" depart="2440.80">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4069" type="bg_passenger" depart="2441.40">
        <route edges="D3D4 D4D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4070" type="bg_passenger" depart="2442.00">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4071" type="bg_passenger" depart="2442.60">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg4072" type="bg_passenger" depart="2443.20">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4073" type="bg_passenger" depart="2443.80">
        <route edges="B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4074" type="bg_passenger" depart="2444.40">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4075" type="bg_passenger" depart="2445.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg4076" type="bg_passenger" depart="2445.60">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg4077" type="bg_passenger" depart="2446.20">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4078" type="bg_passenger" depart="2446.80">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg4079" type="bg_passenger" depart="2447.40">
        <route edges="B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4080" type="bg_passenger" depart="2448.00">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4081" type="bg_passenger" depart="2448.60">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg4082" type="bg_passenger" depart="2449.20">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4083" type="bg_passenger" depart="2449.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4084" type="bg_passenger" depart="2450.40">
        <route edges="E0E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg4085" type="bg_passenger" depart="2451.00">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4086" type="bg_passenger" depart="2451.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4087" type="bg_passenger" depart="2452.20">
        <route edges="F4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4088" type="bg_passenger" depart="2452.80">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4089" type="bg_passenger" depart="2453.40">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4090" type="bg_passenger" depart="2454.00">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg4091" type="bg_passenger" depart="2454.60">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4092" type="bg_passenger" depart="2455.20">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4093" type="bg_passenger" depart="2455.80">
        <route edges="C3C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg4094" type="bg_passenger" depart="2456.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg4095" type="bg_passenger" depart="2457.00">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4096" type="bg_passenger" depart="2457.60">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg4097" type="bg_passenger" depart="2458.20">
        <route edges="E3E4 E4E5 E5E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4098" type="bg_passenger" depart="2458.80">
        <route edges="B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4099" type="bg_passenger" depart="2459.40">
        <route edges="F2E2 E2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4100" type="bg_passenger" depart="2460.00">
        <route edges="B5B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4101" type="bg_passenger" depart="2460.60">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg4102" type="bg_passenger" depart="2461.20">
        <route edges="G2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4103" type="bg_passenger" depart="2461.80">
        <route edges="D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg4104" type="bg_passenger" depart="2462.40">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4105" type="bg_passenger" depart="2463.00">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4106" type="bg_passenger" depart="2463.60">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4107" type="bg_passenger" depart="2464.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4108" type="bg_passenger" depart="2464.80">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4109" type="bg_passenger" depart="2465.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg4110" type="bg_passenger" depart="2466.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4111" type="bg_passenger" depart="2466.60">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4112" type="bg_passenger" depart="2467.20">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg4113" type="bg_passenger" depart="2467.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4114" type="bg_passenger" depart="2468.40">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4115" type="bg_passenger" depart="2469.00">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg4116" type="bg_passenger" depart="2469.60">
        <route edges="B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4117" type="bg_passenger" depart="2470.20">
        <route edges="F3E3 E3E4 E4E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4118" type="bg_passenger" depart="2470.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg4119" type="bg_passenger" depart="2471.40">
        <route edges="C5C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4120" type="bg_passenger" depart="2472.00">
        <route edges="C4C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4121" type="bg_passenger" depart="2472.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4122" type="bg_passenger" depart="2473.20">
        <route edges="B4B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg4123" type="bg_passenger" depart="2473.80">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4124" type="bg_passenger" depart="2474.40">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg4125" type="bg_passenger" depart="2475.00">
        <route edges="C2D2 D2D3 D3D4 D4C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg4126" type="bg_passenger" depart="2475.60">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4127" type="bg_passenger" depart="2476.20">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4128" type="bg_passenger" depart="2476.80">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4129" type="bg_passenger" depart="2477.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4130" type="bg_passenger" depart="2478.00">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4131" type="bg_passenger" depart="2478.60">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg4132" type="bg_passenger" depart="2479.20">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4133" type="bg_passenger" depart="2479.80">
        <route edges="A3B3 B3B4 B4B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg4134" type="bg_passenger" depart="2480.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4135" type="bg_passenger" depart="2481.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg4136" type="bg_passenger" depart="2481.60">
        <route edges="A3B3 B3C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4137" type="bg_passenger" depart="2482.20">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg4138" type="bg_passenger" depart="2482.80">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4139" type="bg_passenger" depart="2483.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4140" type="bg_passenger" depart="2484.00">
        <route edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4141" type="bg_passenger" depart="2484.60">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4142" type="bg_passenger" depart="2485.20">
        <route edges="F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4143" type="bg_passenger" depart="2485.80">
        <route edges="F4E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4144" type="bg_passenger" depart="2486.40">
        <route edges="C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4145" type="bg_passenger" depart="2487.00">
        <route edges="B5A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4146" type="bg_passenger" depart="2487.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg4147" type="bg_passenger" depart="2488.20">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg4148" type="bg_passenger" depart="2488.80">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4149" type="bg_passenger" depart="2489.40">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4150" type="bg_passenger" depart="2490.00">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg4151" type="bg_passenger" depart="2490.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4152" type="bg_passenger" depart="2491.20">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4153" type="bg_passenger" depart="2491.80">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg4154" type="bg_passenger" depart="2492.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4155" type="bg_passenger" depart="2493.00">
        <route edges="E2D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4156" type="bg_passenger" depart="2493.60">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4157" type="bg_passenger" depart="2494.20">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4158" type="bg_passenger" depart="2494.80">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4159" type="bg_passenger" depart="2495.40">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg4160" type="bg_passenger" depart="2496.00">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4161" type="bg_passenger" depart="2496.60">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg4162" type="bg_passenger" depart="2497.20">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4163" type="bg_passenger" depart="2497.80">
        <route edges="E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4164" type="bg_passenger" depart="2498.40">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3"/>
    </vehicle>
    <vehicle id="bg4165" type="bg_passenger" depart="2499.00">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4166" type="bg_passenger" depart="2499.60">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4167" type="bg_passenger" depart="2500.20">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4168" type="bg_passenger" depart="2500.80">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4169" type="bg_passenger" depart="2501.40">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg4170" type="bg_passenger" depart="2502.00">
        <route edges="B6B5 B5B4 B4C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg4171" type="bg_passenger" depart="2502.60">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg4172" type="bg_passenger" depart="2503.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4173" type="bg_passenger" depart="2503.80">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4174" type="bg_passenger" depart="2504.40">
        <route edges="E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4175" type="bg_passenger" depart="2505.00">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4176" type="bg_passenger" depart="2505.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4177" type="bg_passenger" depart="2506.20">
        <route edges="E2E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4178" type="bg_passenger" depart="2506.80">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4179" type="bg_passenger" depart="2507.40">
        <route edges="B4B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4180" type="bg_passenger" depart="2508.00">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4181" type="bg_passenger" depart="2508.60">
        <route edges="G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4182" type="bg_passenger" depart="2509.20">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg4183" type="bg_passenger" depart="2509.80">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4184" type="bg_passenger" depart="2510.40">
        <route edges="G4F4 F4E4 E4D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4185" type="bg_passenger" depart="2511.00">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg4186" type="bg_passenger" depart="2511.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4187" type="bg_passenger" depart="2512.20">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4188" type="bg_passenger" depart="2512.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4189" type="bg_passenger" depart="2513.40">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4190" type="bg_passenger" depart="2514.00">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4191" type="bg_passenger" depart="2514.60">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg4192" type="bg_passenger" depart="2515.20">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4193" type="bg_passenger" depart="2515.80">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4194" type="bg_passenger" depart="2516.40">
        <route edges="C5C4 C4C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg4195" type="bg_passenger" depart="2517.00">
        <route edges="F5G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg4196" type="bg_passenger" depart="2517.60">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4197" type="bg_passenger" depart="2518.20">
        <route edges="G6G5 G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4198" type="bg_passenger" depart="2518.80">
        <route edges="E4F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4199" type="bg_passenger" depart="2519.40">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4200" type="bg_passenger" depart="2520.00">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg4201" type="bg_passenger" depart="2520.60">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4202" type="bg_passenger" depart="2521.20">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4203" type="bg_passenger" depart="2521.80">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4204" type="bg_passenger" depart="2522.40">
        <route edges="G6F6 F6E6 E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4205" type="bg_passenger" depart="2523.00">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4206" type="bg_passenger" depart="2523.60">
        <route edges="G4F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4207" type="bg_passenger" depart="2524.20">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg4208" type="bg_passenger" depart="2524.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg4209" type="bg_passenger" depart="2525.40">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4210" type="bg_passenger" depart="2526.00">
        <route edges="D4D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4211" type="bg_passenger" depart="2526.60">
        <route edges="A6A5 A5A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4212" type="bg_passenger" depart="2527.20">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4213" type="bg_passenger" depart="2527.80">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4214" type="bg_passenger" depart="2528.40">
        <route edges="F1E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4215" type="bg_passenger" depart="2529.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4216" type="bg_passenger" depart="2529.60">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4217" type="bg_passenger" depart="2530.20">
        <route edges="F2F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4218" type="bg_passenger" depart="2530.80">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg4219" type="bg_passenger" depart="2531.40">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4220" type="bg_passenger" depart="2532.00">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4221" type="bg_passenger" depart="2532.60">
        <route edges="D2E2 E2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4222" type="bg_passenger" depart="2533.20">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4223" type="bg_passenger" depart="2533.80">
        <route edges="E1E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg4224" type="bg_passenger" depart="2534.40">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4225" type="bg_passenger" depart="2535.00">
        <route edges="C6B6 B6B5 B5B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4226" type="bg_passenger" depart="2535.60">
        <route edges="G1F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4227" type="bg_passenger" depart="2536.20">
        <route edges="G0F0 F0F1 F1F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4228" type="bg_passenger" depart="2536.80">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4229" type="bg_passenger" depart="2537.40">
        <route edges="B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4230" type="bg_passenger" depart="2538.00">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4231" type="bg_passenger" depart="2538.60">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4232" type="bg_passenger" depart="2539.20">
        <route edges="D4D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4233" type="bg_passenger" depart="2539.80">
        <route edges="D3D4 D4D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4234" type="bg_passenger" depart="2540.40">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4235" type="bg_passenger" depart="2541.00">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4236" type="bg_passenger" depart="2541.60">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4237" type="bg_passenger" depart="2542.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4238" type="bg_passenger" depart="2542.80">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg4239" type="bg_passenger" depart="2543.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg4240" type="bg_passenger" depart="2544.00">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg4241" type="bg_passenger" depart="2544.60">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4242" type="bg_passenger" depart="2545.20">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4243" type="bg_passenger" depart="2545.80">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4244" type="bg_passenger" depart="2546.40">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4245" type="bg_passenger" depart="2547.00">
        <route edges="F0E0 E0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg4246" type="bg_passenger" depart="2547.60">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4247" type="bg_passenger" depart="2548.20">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4248" type="bg_passenger" depart="2548.80">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4249" type="bg_passenger" depart="2549.40">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4250" type="bg_passenger" depart="2550.00">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4251" type="bg_passenger" depart="2550.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4252" type="bg_passenger" depart="2551.20">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4253" type="bg_passenger" depart="2551.80">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4254" type="bg_passenger" depart="2552.40">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4255" type="bg_passenger" depart="2553.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4256" type="bg_passenger" depart="2553.60">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4257" type="bg_passenger" depart="2554.20">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4258" type="bg_passenger" depart="2554.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4259" type="bg_passenger" depart="2555.40">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg4260" type="bg_passenger" depart="2556.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4261" type="bg_passenger" depart="2556.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg4262" type="bg_passenger" depart="2557.20">
        <route edges="D5E5 E5E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg4263" type="bg_passenger" depart="2557.80">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4264" type="bg_passenger" depart="2558.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4265" type="bg_passenger" depart="2559.00">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4266" type="bg_passenger" depart="2559.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg4267" type="bg_passenger" depart="2560.20">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4268" type="bg_passenger" depart="2560.80">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg4269" type="bg_passenger" depart="2561.40">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg4270" type="bg_passenger" depart="2562.00">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4271" type="bg_passenger" depart="2562.60">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg4272" type="bg_passenger" depart="2563.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4273" type="bg_passenger" depart="2563.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4274" type="bg_passenger" depart="2564.40">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4275" type="bg_passenger" depart="2565.00">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4276" type="bg_passenger" depart="2565.60">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg4277" type="bg_passenger" depart="2566.20">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4278" type="bg_passenger" depart="2566.80">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4279" type="bg_passenger" depart="2567.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4280" type="bg_passenger" depart="2568.00">
        <route edges="E6E5 E5D5 D5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4281" type="bg_passenger" depart="2568.60">
        <route edges="B5A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4282" type="bg_passenger" depart="2569.20">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4283" type="bg_passenger" depart="2569.80">
        <route edges="F5F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg4284" type="bg_passenger" depart="2570.40">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg4285" type="bg_passenger" depart="2571.00">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4286" type="bg_passenger" depart="2571.60">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4287" type="bg_passenger" depart="2572.20">
        <route edges="D3D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4288" type="bg_passenger" depart="2572.80">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4289" type="bg_passenger" depart="2573.40">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4290" type="bg_passenger" depart="2574.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4291" type="bg_passenger" depart="2574.60">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4292" type="bg_passenger" depart="2575.20">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4293" type="bg_passenger" depart="2575.80">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4294" type="bg_passenger" depart="2576.40">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4295" type="bg_passenger" depart="2577.00">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg4296" type="bg_passenger" depart="2577.60">
        <route edges="D3E3 E3F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4297" type="bg_passenger" depart="2578.20">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg4298" type="bg_passenger" depart="2578.80">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4299" type="bg_passenger" depart="2579.40">
        <route edges="D4E4 E4E5 E5E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4300" type="bg_passenger" depart="2580.00">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg4301" type="bg_passenger" depart="2580.60">
        <route edges="F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4302" type="bg_passenger" depart="2581.20">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg4303" type="bg_passenger" depart="2581.80">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4304" type="bg_passenger" depart="2582.40">
        <route edges="A5A4 A4A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4305" type="bg_passenger" depart="2583.00">
        <route edges="C3B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4306" type="bg_passenger" depart="2583.60">
        <route edges="D3C3 C3B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4307" type="bg_passenger" depart="2584.20">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg4308" type="bg_passenger" depart="2584.80">
        <route edges="A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4309" type="bg_passenger" depart="2585.40">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg4310" type="bg_passenger" depart="2586.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg4311" type="bg_passenger" depart="2586.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg4312" type="bg_passenger" depart="2587.20">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg4313" type="bg_passenger" depart="2587.80">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4314" type="bg_passenger" depart="2588.40">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4315" type="bg_passenger" depart="2589.00">
        <route edges="F1F2 F2E2 E2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg4316" type="bg_passenger" depart="2589.60">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg4317" type="bg_passenger" depart="2590.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4318" type="bg_passenger" depart="2590.80">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4319" type="bg_passenger" depart="2591.40">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4320" type="bg_passenger" depart="2592.00">
        <route edges="A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4321" type="bg_passenger" depart="2592.60">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4322" type="bg_passenger" depart="2593.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3"/>
    </vehicle>
    <vehicle id="bg4323" type="bg_passenger" depart="2593.80">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4324" type="bg_passenger" depart="2594.40">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4325" type="bg_passenger" depart="2595.00">
        <route edges="B5C5 C5D5 D5D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg4326" type="bg_passenger" depart="2595.60">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4327" type="bg_passenger" depart="2596.20">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg4328" type="bg_passenger" depart="2596.80">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4329" type="bg_passenger" depart="2597.40">
        <route edges="B6B5 B5B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4330" type="bg_passenger" depart="2598.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4331" type="bg_passenger" depart="2598.60">
        <route edges="C5C4 C4D4 D4E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4332" type="bg_passenger" depart="2599.20">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4333" type="bg_passenger" depart="2599.80">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4334" type="bg_passenger" depart="2600.40">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4335" type="bg_passenger" depart="2601.00">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4336" type="bg_passenger" depart="2601.60">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4337" type="bg_passenger" depart="2602.20">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4338" type="bg_passenger" depart="2602.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg4339" type="bg_passenger" depart="2603.40">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4340" type="bg_passenger" depart="2604.00">
        <route edges="B2C2 C2D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4341" type="bg_passenger" depart="2604.60">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4342" type="bg_passenger" depart="2605.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg4343" type="bg_passenger" depart="2605.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4344" type="bg_passenger" depart="2606.40">
        <route edges="A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4345" type="bg_passenger" depart="2607.00">
        <route edges="B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4346" type="bg_passenger" depart="2607.60">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4347" type="bg_passenger" depart="2608.20">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg4348" type="bg_passenger" depart="2608.80">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4349" type="bg_passenger" depart="2609.40">
        <route edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4350" type="bg_passenger" depart="2610.00">
        <route edges="D4D3 D3D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg4351" type="bg_passenger" depart="2610.60">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4352" type="bg_passenger" depart="2611.20">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg4353" type="bg_passenger" depart="2611.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4354" type="bg_passenger" depart="2612.40">
        <route edges="E6E5 E5E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg4355" type="bg_passenger" depart="2613.00">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4356" type="bg_passenger" depart="2613.60">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4357" type="bg_passenger" depart="2614.20">
        <route edges="E4E3 E3E2 E2E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4358" type="bg_passenger" depart="2614.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4359" type="bg_passenger" depart="2615.40">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4360" type="bg_passenger" depart="2616.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg4361" type="bg_passenger" depart="2616.60">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4362" type="bg_passenger" depart="2617.20">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4363" type="bg_passenger" depart="2617.80">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4364" type="bg_passenger" depart="2618.40">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg4365" type="bg_passenger" depart="2619.00">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4366" type="bg_passenger" depart="2619.60">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg4367" type="bg_passenger" depart="2620.20">
        <route edges="G1F1 F1E1 E1E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4368" type="bg_passenger" depart="2620.80">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4369" type="bg_passenger" depart="2621.40">
        <route edges="F4F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg4370" type="bg_passenger" depart="2622.00">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4371" type="bg_passenger" depart="2622.60">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4"/>
    </vehicle>
    <vehicle id="bg4372" type="bg_passenger" depart="2623.20">
        <route edges="C2C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4373" type="bg_passenger" depart="2623.80">
        <route edges="D6D5 D5D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4374" type="bg_passenger" depart="2624.40">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg4375" type="bg_passenger" depart="2625.00">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4376" type="bg_passenger" depart="2625.60">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4377" type="bg_passenger" depart="2626.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg4378" type="bg_passenger" depart="2626.80">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4379" type="bg_passenger" depart="2627.40">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4380" type="bg_passenger" depart="2628.00">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg4381" type="bg_passenger" depart="2628.60">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4382" type="bg_passenger" depart="2629.20">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4383" type="bg_passenger" depart="2629.80">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg4384" type="bg_passenger" depart="2630.40">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg4385" type="bg_passenger" depart="2631.00">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4386" type="bg_passenger" depart="2631.60">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4387" type="bg_passenger" depart="2632.20">
        <route edges="C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg4388" type="bg_passenger" depart="2632.80">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4389" type="bg_passenger" depart="2633.40">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4390" type="bg_passenger" depart="2634.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg4391" type="bg_passenger" depart="2634.60">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg4392" type="bg_passenger" depart="2635.20">
        <route edges="E6D6 D6C6 C6C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4393" type="bg_passenger" depart="2635.80">
        <route edges="D6D5 D5D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg4394" type="bg_passenger" depart="2636.40">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4395" type="bg_passenger" depart="2637.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg4396" type="bg_passenger" depart="2637.60">
        <route edges="D6D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4397" type="bg_passenger" depart="2638.20">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg4398" type="bg_passenger" depart="2638.80">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4399" type="bg_passenger" depart="2639.40">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg4400" type="bg_passenger" depart="2640.00">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4401" type="bg_passenger" depart="2640.60">
        <route edges="B6B5 B5B4 B4B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg4402" type="bg_passenger" depart="2641.20">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4403" type="bg_passenger" depart="2641.80">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4404" type="bg_passenger" depart="2642.40">
        <route edges="D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg4405" type="bg_passenger" depart="2643.00">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4406" type="bg_passenger" depart="2643.60">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg4407" type="bg_passenger" depart="2644.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4408" type="bg_passenger" depart="2644.80">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4409" type="bg_passenger" depart="2645.40">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4410" type="bg_passenger" depart="2646.00">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4411" type="bg_passenger" depart="2646.60">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4412" type="bg_passenger" depart="2647.20">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4413" type="bg_passenger" depart="2647.80">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg4414" type="bg_passenger" depart="2648.40">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4415" type="bg_passenger" depart="2649.00">
        <route edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg4416" type="bg_passenger" depart="2649.60">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4417" type="bg_passenger" depart="2650.20">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg4418" type="bg_passenger" depart="2650.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4419" type="bg_passenger" depart="2651.40">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4420" type="bg_passenger" depart="2652.00">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4421" type="bg_passenger" depart="2652.60">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4422" type="bg_passenger" depart="2653.20">
        <route edges="C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4423" type="bg_passenger" depart="2653.80">
        <route edges="D3D2 D2E2 E2F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4424" type="bg_passenger" depart="2654.40">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4425" type="bg_passenger" depart="2655.00">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4426" type="bg_passenger" depart="2655.60">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4427" type="bg_passenger" depart="2656.20">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg4428" type="bg_passenger" depart="2656.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4429" type="bg_passenger" depart="2657.40">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg4430" type="bg_passenger" depart="2658.00">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4431" type="bg_passenger" depart="2658.60">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4432" type="bg_passenger" depart="2659.20">
        <route edges="E2D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4433" type="bg_passenger" depart="2659.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg4434" type="bg_passenger" depart="2660.40">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg4435" type="bg_passenger" depart="2661.00">
        <route edges="C2D2 D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4436" type="bg_passenger" depart="2661.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg4437" type="bg_passenger" depart="2662.20">
        <route edges="B6B5 B5B4 B4B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4438" type="bg_passenger" depart="2662.80">
        <route edges="D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4439" type="bg_passenger" depart="2663.40">
        <route edges="C3D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4440" type="bg_passenger" depart="2664.00">
        <route edges="C6C5 C5C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4441" type="bg_passenger" depart="2664.60">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4442" type="bg_passenger" depart="2665.20">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4443" type="bg_passenger" depart="2665.80">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4444" type="bg_passenger" depart="2666.40">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4445" type="bg_passenger" depart="2667.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4446" type="bg_passenger" depart="2667.60">
        <route edges="D2C2 C2B2 B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg4447" type="bg_passenger" depart="2668.20">
        <route edges="B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4448" type="bg_passenger" depart="2668.80">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4449" type="bg_passenger" depart="2669.40">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg4450" type="bg_passenger" depart="2670.00">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg4451" type="bg_passenger" depart="2670.60">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg4452" type="bg_passenger" depart="2671.20">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg4453" type="bg_passenger" depart="2671.80">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4454" type="bg_passenger" depart="2672.40">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg4455" type="bg_passenger" depart="2673.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4456" type="bg_passenger" depart="2673.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4457" type="bg_passenger" depart="2674.20">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg4458" type="bg_passenger" depart="2674.80">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4459" type="bg_passenger" depart="2675.40">
        <route edges="C4D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4460" type="bg_passenger" depart="2676.00">
        <route edges="A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4461" type="bg_passenger" depart="2676.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4462" type="bg_passenger" depart="2677.20">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4463" type="bg_passenger" depart="2677.80">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4464" type="bg_passenger" depart="2678.40">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4465" type="bg_passenger" depart="2679.00">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4466" type="bg_passenger" depart="2679.60">
        <route edges="D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg4467" type="bg_passenger" depart="2680.20">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4468" type="bg_passenger" depart="2680.80">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4469" type="bg_passenger" depart="2681.40">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4470" type="bg_passenger" depart="2682.00">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4471" type="bg_passenger" depart="2682.60">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg4472" type="bg_passenger" depart="2683.20">
        <route edges="F6G6 G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg4473" type="bg_passenger" depart="2683.80">
        <route edges="F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4474" type="bg_passenger" depart="2684.40">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4475" type="bg_passenger" depart="2685.00">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4476" type="bg_passenger" depart="2685.60">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4477" type="bg_passenger" depart="2686.20">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4478" type="bg_passenger" depart="2686.80">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4479" type="bg_passenger" depart="2687.40">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4480" type="bg_passenger" depart="2688.00">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4481" type="bg_passenger" depart="2688.60">
        <route edges="D4D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4482" type="bg_passenger" depart="2689.20">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4483" type="bg_passenger" depart="2689.80">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4484" type="bg_passenger" depart="2690.40">
        <route edges="A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4485" type="bg_passenger" depart="2691.00">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg4486" type="bg_passenger" depart="2691.60">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4487" type="bg_passenger" depart="2692.20">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4488" type="bg_passenger" depart="2692.80">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg4489" type="bg_passenger" depart="2693.40">
        <route edges="C1C2 C2D2 D2E2 E2F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4490" type="bg_passenger" depart="2694.00">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4491" type="bg_passenger" depart="2694.60">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4492" type="bg_passenger" depart="2695.20">
        <route edges="F3E3 E3E2 E2E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4493" type="bg_passenger" depart="2695.80">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4494" type="bg_passenger" depart="2696.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg4495" type="bg_passenger" depart="2697.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4496" type="bg_passenger" depart="2697.60">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4497" type="bg_passenger" depart="2698.20">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4498" type="bg_passenger" depart="2698.80">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg4499" type="bg_passenger" depart="2699.40">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4500" type="bg_passenger" depart="2700.00">
        <route edges="E5E4 E4E3 E3E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4501" type="bg_passenger" depart="2700.60">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4502" type="bg_passenger" depart="2701.20">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4503" type="bg_passenger" depart="2701.80">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4504" type="bg_passenger" depart="2702.40">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4505" type="bg_passenger" depart="2703.00">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg4506" type="bg_passenger" depart="2703.60">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4507" type="bg_passenger" depart="2704.20">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4508" type="bg_passenger" depart="2704.80">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4509" type="bg_passenger" depart="2705.40">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2G2"/>
    </vehicle>
    <vehicle id="bg4510" type="bg_passenger" depart="2706.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4511" type="bg_passenger" depart="2706.60">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4512" type="bg_passenger" depart="2707.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4513" type="bg_passenger" depart="2707.80">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg4514" type="bg_passenger" depart="2708.40">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg4515" type="bg_passenger" depart="2709.00">
        <route edges="C6C5 C5C4 C4C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg4516" type="bg_passenger" depart="2709.60">
        <route edges="A1B1 B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4517" type="bg_passenger" depart="2710.20">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg4518" type="bg_passenger" depart="2710.80">
        <route edges="G2F2 F2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4519" type="bg_passenger" depart="2711.40">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4520" type="bg_passenger" depart="2712.00">
        <route edges="D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg4521" type="bg_passenger" depart="2712.60">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4522" type="bg_passenger" depart="2713.20">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg4523" type="bg_passenger" depart="2713.80">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4524" type="bg_passenger" depart="2714.40">
        <route edges="E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4525" type="bg_passenger" depart="2715.00">
        <route edges="F2E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4526" type="bg_passenger" depart="2715.60">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4527" type="bg_passenger" depart="2716.20">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg4528" type="bg_passenger" depart="2716.80">
        <route edges="C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4529" type="bg_passenger" depart="2717.40">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg4530" type="bg_passenger" depart="2718.00">
        <route edges="E5E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg4531" type="bg_passenger" depart="2718.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4532" type="bg_passenger" depart="2719.20">
        <route edges="F5G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4533" type="bg_passenger" depart="2719.80">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4534" type="bg_passenger" depart="2720.40">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4535" type="bg_passenger" depart="2721.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4536" type="bg_passenger" depart="2721.60">
        <route edges="C3D3 D3E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg4537" type="bg_passenger" depart="2722.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg4538" type="bg_passenger" depart="2722.80">
        <route edges="E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4539" type="bg_passenger" depart="2723.40">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4540" type="bg_passenger" depart="2724.00">
        <route edges="F3F2 F2E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4541" type="bg_passenger" depart="2724.60">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4542" type="bg_passenger" depart="2725.20">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg4543" type="bg_passenger" depart="2725.80">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg4544" type="bg_passenger" depart="2726.40">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4545" type="bg_passenger" depart="2727.00">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4546" type="bg_passenger" depart="2727.60">
        <route edges="D5E5 E5E4 E4E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg4547" type="bg_passenger" depart="2728.20">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4548" type="bg_passenger" depart="2728.80">
        <route edges="A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg4549" type="bg_passenger" depart="2729.40">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4550" type="bg_passenger" depart="2730.00">
        <route edges="D1D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4551" type="bg_passenger" depart="2730.60">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4552" type="bg_passenger" depart="2731.20">
        <route edges="E4F4 F4F5 F5F6 F6E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg4553" type="bg_passenger" depart="2731.80">
        <route edges="F3G3 G3G2 G2F2 F2E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4554" type="bg_passenger" depart="2732.40">
        <route edges="G5G6 G6F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4555" type="bg_passenger" depart="2733.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4556" type="bg_passenger" depart="2733.60">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg4557" type="bg_passenger" depart="2734.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4558" type="bg_passenger" depart="2734.80">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg4559" type="bg_passenger" depart="2735.40">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4560" type="bg_passenger" depart="2736.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4561" type="bg_passenger" depart="2736.60">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4562" type="bg_passenger" depart="2737.20">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4563" type="bg_passenger" depart="2737.80">
        <route edges="E4E5 E5E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg4564" type="bg_passenger" depart="2738.40">
        <route edges="A4A5 A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg4565" type="bg_passenger" depart="2739.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4566" type="bg_passenger" depart="2739.60">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4567" type="bg_passenger" depart="2740.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg4568" type="bg_passenger" depart="2740.80">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4569" type="bg_passenger" depart="2741.40">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg4570" type="bg_passenger" depart="2742.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4571" type="bg_passenger" depart="2742.60">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4572" type="bg_passenger" depart="2743.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4573" type="bg_passenger" depart="2743.80">
        <route edges="D1D2 D2E2 E2F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg4574" type="bg_passenger" depart="2744.40">
        <route edges="G6G5 G5G4 G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4575" type="bg_passenger" depart="2745.00">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4576" type="bg_passenger" depart="2745.60">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4577" type="bg_passenger" depart="2746.20">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg4578" type="bg_passenger" depart="2746.80">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg4579" type="bg_passenger" depart="2747.40">
        <route edges="C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4580" type="bg_passenger" depart="2748.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4581" type="bg_passenger" depart="2748.60">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4582" type="bg_passenger" depart="2749.20">
        <route edges="F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4583" type="bg_passenger" depart="2749.80">
        <route edges="D2C2 C2B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg4584" type="bg_passenger" depart="2750.40">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg4585" type="bg_passenger" depart="2751.00">
        <route edges="E3E4 E4E5 E5D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4586" type="bg_passenger" depart="2751.60">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4587" type="bg_passenger" depart="2752.20">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4588" type="bg_passenger" depart="2752.80">
        <route edges="C3B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4589" type="bg_passenger" depart="2753.40">
        <route edges="D2D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4590" type="bg_passenger" depart="2754.00">
        <route edges="A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4591" type="bg_passenger" depart="2754.60">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4592" type="bg_passenger" depart="2755.20">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg4593" type="bg_passenger" depart="2755.80">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg4594" type="bg_passenger" depart="2756.40">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4595" type="bg_passenger" depart="2757.00">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg4596" type="bg_passenger" depart="2757.60">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4597" type="bg_passenger" depart="2758.20">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4598" type="bg_passenger" depart="2758.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4599" type="bg_passenger" depart="2759.40">
        <route edges="F5F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4600" type="bg_passenger" depart="2760.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4601" type="bg_passenger" depart="2760.60">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4602" type="bg_passenger" depart="2761.20">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4603" type="bg_passenger" depart="2761.80">
        <route edges="C4C3 C3D3 D3E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg4604" type="bg_passenger" depart="2762.40">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4605" type="bg_passenger" depart="2763.00">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg4606" type="bg_passenger" depart="2763.60">
        <route edges="C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg4607" type="bg_passenger" depart="2764.20">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4608" type="bg_passenger" depart="2764.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4609" type="bg_passenger" depart="2765.40">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4610" type="bg_passenger" depart="2766.00">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4611" type="bg_passenger" depart="2766.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4612" type="bg_passenger" depart="2767.20">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4613" type="bg_passenger" depart="2767.80">
        <route edges="C6C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4614" type="bg_passenger" depart="2768.40">
        <route edges="E3D3 D3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4615" type="bg_passenger" depart="2769.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4616" type="bg_passenger" depart="2769.60">
        <route edges="G5G4 G4G3 G3G2 G2G1 G1F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4617" type="bg_passenger" depart="2770.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg4618" type="bg_passenger" depart="2770.80">
        <route edges="G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4619" type="bg_passenger" depart="2771.40">
        <route edges="D2D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4620" type="bg_passenger" depart="2772.00">
        <route edges="C4C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4621" type="bg_passenger" depart="2772.60">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4622" type="bg_passenger" depart="2773.20">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4623" type="bg_passenger" depart="2773.80">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4624" type="bg_passenger" depart="2774.40">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg4625" type="bg_passenger" depart="2775.00">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg4626" type="bg_passenger" depart="2775.60">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg4627" type="bg_passenger" depart="2776.20">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg4628" type="bg_passenger" depart="2776.80">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg4629" type="bg_passenger" depart="2777.40">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg4630" type="bg_passenger" depart="2778.00">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4631" type="bg_passenger" depart="2778.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg4632" type="bg_passenger" depart="2779.20">
        <route edges="F3F4 F4E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4633" type="bg_passenger" depart="2779.80">
        <route edges="D5C5 C5B5 B5A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4634" type="bg_passenger" depart="2780.40">
        <route edges="A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4635" type="bg_passenger" depart="2781.00">
        <route edges="G2F2 F2E2 E2D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg4636" type="bg_passenger" depart="2781.60">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg4637" type="bg_passenger" depart="2782.20">
        <route edges="F5E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg4638" type="bg_passenger" depart="2782.80">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4639" type="bg_passenger" depart="2783.40">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4640" type="bg_passenger" depart="2784.00">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4641" type="bg_passenger" depart="2784.60">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg4642" type="bg_passenger" depart="2785.20">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4643" type="bg_passenger" depart="2785.80">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg4644" type="bg_passenger" depart="2786.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4645" type="bg_passenger" depart="2787.00">
        <route edges="F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4646" type="bg_passenger" depart="2787.60">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4647" type="bg_passenger" depart="2788.20">
        <route edges="E2E3 E3E4 E4E5 E5E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4648" type="bg_passenger" depart="2788.80">
        <route edges="D5D4 D4E4 E4F4 F4G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4649" type="bg_passenger" depart="2789.40">
        <route edges="F0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg4650" type="bg_passenger" depart="2790.00">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg4651" type="bg_passenger" depart="2790.60">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4652" type="bg_passenger" depart="2791.20">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg4653" type="bg_passenger" depart="2791.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg4654" type="bg_passenger" depart="2792.40">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4655" type="bg_passenger" depart="2793.00">
        <route edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg4656" type="bg_passenger" depart="2793.60">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4657" type="bg_passenger" depart="2794.20">
        <route edges="E3F3 F3G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4658" type="bg_passenger" depart="2794.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg4659" type="bg_passenger" depart="2795.40">
        <route edges="D2E2 E2F2 F2G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4660" type="bg_passenger" depart="2796.00">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4661" type="bg_passenger" depart="2796.60">
        <route edges="G0G1 G1F1 F1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4662" type="bg_passenger" depart="2797.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg4663" type="bg_passenger" depart="2797.80">
        <route edges="E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4664" type="bg_passenger" depart="2798.40">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4665" type="bg_passenger" depart="2799.00">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4666" type="bg_passenger" depart="2799.60">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4667" type="bg_passenger" depart="2800.20">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4668" type="bg_passenger" depart="2800.80">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4669" type="bg_passenger" depart="2801.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4670" type="bg_passenger" depart="2802.00">
        <route edges="B5B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4671" type="bg_passenger" depart="2802.60">
        <route edges="F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4672" type="bg_passenger" depart="2803.20">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4673" type="bg_passenger" depart="2803.80">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg4674" type="bg_passenger" depart="2804.40">
        <route edges="E6E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg4675" type="bg_passenger" depart="2805.00">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4676" type="bg_passenger" depart="2805.60">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg4677" type="bg_passenger" depart="2806.20">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4678" type="bg_passenger" depart="2806.80">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4679" type="bg_passenger" depart="2807.40">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4680" type="bg_passenger" depart="2808.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4681" type="bg_passenger" depart="2808.60">
        <route edges="B4B3 B3C3 C3D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4682" type="bg_passenger" depart="2809.20">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4683" type="bg_passenger" depart="2809.80">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4684" type="bg_passenger" depart="2810.40">
        <route edges="E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4685" type="bg_passenger" depart="2811.00">
        <route edges="G5F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg4686" type="bg_passenger" depart="2811.60">
        <route edges="G2F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg4687" type="bg_passenger" depart="2812.20">
        <route edges="D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4688" type="bg_passenger" depart="2812.80">
        <route edges="D5D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg4689" type="bg_passenger" depart="2813.40">
        <route edges="D4D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4690" type="bg_passenger" depart="2814.00">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4691" type="bg_passenger" depart="2814.60">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4692" type="bg_passenger" depart="2815.20">
        <route edges="F4G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4693" type="bg_passenger" depart="2815.80">
        <route edges="C5B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg4694" type="bg_passenger" depart="2816.40">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4695" type="bg_passenger" depart="2817.00">
        <route edges="E1E2 E2E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4696" type="bg_passenger" depart="2817.60">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg4697" type="bg_passenger" depart="2818.20">
        <route edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4698" type="bg_passenger" depart="2818.80">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4699" type="bg_passenger" depart="2819.40">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4700" type="bg_passenger" depart="2820.00">
        <route edges="F1F2 F2F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg4701" type="bg_passenger" depart="2820.60">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4702" type="bg_passenger" depart="2821.20">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4703" type="bg_passenger" depart="2821.80">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg4704" type="bg_passenger" depart="2822.40">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg4705" type="bg_passenger" depart="2823.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4706" type="bg_passenger" depart="2823.60">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4707" type="bg_passenger" depart="2824.20">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4708" type="bg_passenger" depart="2824.80">
        <route edges="C0C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4709" type="bg_passenger" depart="2825.40">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4710" type="bg_passenger" depart="2826.00">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg4711" type="bg_passenger" depart="2826.60">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg4712" type="bg_passenger" depart="2827.20">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg4713" type="bg_passenger" depart="2827.80">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4714" type="bg_passenger" depart="2828.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4715" type="bg_passenger" depart="2829.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4716" type="bg_passenger" depart="2829.60">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4717" type="bg_passenger" depart="2830.20">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg4718" type="bg_passenger" depart="2830.80">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4719" type="bg_passenger" depart="2831.40">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4720" type="bg_passenger" depart="2832.00">
        <route edges="D4E4 E4F4 F4G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg4721" type="bg_passenger" depart="2832.60">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4722" type="bg_passenger" depart="2833.20">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg4723" type="bg_passenger" depart="2833.80">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg4724" type="bg_passenger" depart="2834.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4725" type="bg_passenger" depart="2835.00">
        <route edges="D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg4726" type="bg_passenger" depart="2835.60">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4727" type="bg_passenger" depart="2836.20">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4728" type="bg_passenger" depart="2836.80">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4729" type="bg_passenger" depart="2837.40">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4730" type="bg_passenger" depart="2838.00">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4731" type="bg_passenger" depart="2838.60">
        <route edges="D2D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4732" type="bg_passenger" depart="2839.20">
        <route edges="C1C2 C2D2 D2E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4733" type="bg_passenger" depart="2839.80">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg4734" type="bg_passenger" depart="2840.40">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4735" type="bg_passenger" depart="2841.00">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg4736" type="bg_passenger" depart="2841.60">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4737" type="bg_passenger" depart="2842.20">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4738" type="bg_passenger" depart="2842.80">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg4739" type="bg_passenger" depart="2843.40">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4740" type="bg_passenger" depart="2844.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg4741" type="bg_passenger" depart="2844.60">
        <route edges="B2C2 C2C3 C3C4 C4C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4742" type="bg_passenger" depart="2845.20">
        <route edges="C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4743" type="bg_passenger" depart="2845.80">
        <route edges="F0F1 F1F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg4744" type="bg_passenger" depart="2846.40">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg4745" type="bg_passenger" depart="2847.00">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg4746" type="bg_passenger" depart="2847.60">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4747" type="bg_passenger" depart="2848.20">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4748" type="bg_passenger" depart="2848.80">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4749" type="bg_passenger" depart="2849.40">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4750" type="bg_passenger" depart="2850.00">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4751" type="bg_passenger" depart="2850.60">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg4752" type="bg_passenger" depart="2851.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4753" type="bg_passenger" depart="2851.80">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4754" type="bg_passenger" depart="2852.40">
        <route edges="D1E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4755" type="bg_passenger" depart="2853.00">
        <route edges="B3B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4756" type="bg_passenger" depart="2853.60">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4757" type="bg_passenger" depart="2854.20">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4758" type="bg_passenger" depart="2854.80">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4759" type="bg_passenger" depart="2855.40">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg4760" type="bg_passenger" depart="2856.00">
        <route edges="G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4761" type="bg_passenger" depart="2856.60">
        <route edges="B4B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4762" type="bg_passenger" depart="2857.20">
        <route edges="B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4763" type="bg_passenger" depart="2857.80">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg4764" type="bg_passenger" depart="2858.40">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4765" type="bg_passenger" depart="2859.00">
        <route edges="E5E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4766" type="bg_passenger" depart="2859.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4767" type="bg_passenger" depart="2860.20">
        <route edges="F2G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg4768" type="bg_passenger" depart="2860.80">
        <route edges="D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg4769" type="bg_passenger" depart="2861.40">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4770" type="bg_passenger" depart="2862.00">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4771" type="bg_passenger" depart="2862.60">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4772" type="bg_passenger" depart="2863.20">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4773" type="bg_passenger" depart="2863.80">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg4774" type="bg_passenger" depart="2864.40">
        <route edges="C4C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg4775" type="bg_passenger" depart="2865.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4776" type="bg_passenger" depart="2865.60">
        <route edges="F6F5 F5F4 F4F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg4777" type="bg_passenger" depart="2866.20">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg4778" type="bg_passenger" depart="2866.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4779" type="bg_passenger" depart="2867.40">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4780" type="bg_passenger" depart="2868.00">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg4781" type="bg_passenger" depart="2868.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg4782" type="bg_passenger" depart="2869.20">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4783" type="bg_passenger" depart="2869.80">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg4784" type="bg_passenger" depart="2870.40">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg4785" type="bg_passenger" depart="2871.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4786" type="bg_passenger" depart="2871.60">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4787" type="bg_passenger" depart="2872.20">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg4788" type="bg_passenger" depart="2872.80">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg4789" type="bg_passenger" depart="2873.40">
        <route edges="B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg4790" type="bg_passenger" depart="2874.00">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4791" type="bg_passenger" depart="2874.60">
        <route edges="G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg4792" type="bg_passenger" depart="2875.20">
        <route edges="G5F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4793" type="bg_passenger" depart="2875.80">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4794" type="bg_passenger" depart="2876.40">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4795" type="bg_passenger" depart="2877.00">
        <route edges="F1F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg4796" type="bg_passenger" depart="2877.60">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4797" type="bg_passenger" depart="2878.20">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg4798" type="bg_passenger" depart="2878.80">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4799" type="bg_passenger" depart="2879.40">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg4800" type="bg_passenger" depart="2880.00">
        <route edges="G3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4801" type="bg_passenger" depart="2880.60">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4802" type="bg_passenger" depart="2881.20">
        <route edges="C5C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4803" type="bg_passenger" depart="2881.80">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg4804" type="bg_passenger" depart="2882.40">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg4805" type="bg_passenger" depart="2883.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg4806" type="bg_passenger" depart="2883.60">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg4807" type="bg_passenger" depart="2884.20">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4808" type="bg_passenger" depart="2884.80">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4809" type="bg_passenger" depart="2885.40">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg4810" type="bg_passenger" depart="2886.00">
        <route edges="G3G2 G2F2 F2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg4811" type="bg_passenger" depart="2886.60">
        <route edges="C6C5 C5C4 C4C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4812" type="bg_passenger" depart="2887.20">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg4813" type="bg_passenger" depart="2887.80">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4814" type="bg_passenger" depart="2888.40">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg4815" type="bg_passenger" depart="2889.00">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4816" type="bg_passenger" depart="2889.60">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg4817" type="bg_passenger" depart="2890.20">
        <route edges="C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4818" type="bg_passenger" depart="2890.80">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4819" type="bg_passenger" depart="2891.40">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg4820" type="bg_passenger" depart="2892.00">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4821" type="bg_passenger" depart="2892.60">
        <route edges="A6A5 A5B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4822" type="bg_passenger" depart="2893.20">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4823" type="bg_passenger" depart="2893.80">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4824" type="bg_passenger" depart="2894.40">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg4825" type="bg_passenger" depart="2895.00">
        <route edges="F3G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg4826" type="bg_passenger" depart="2895.60">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg4827" type="bg_passenger" depart="2896.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg4828" type="bg_passenger" depart="2896.80">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4829" type="bg_passenger" depart="2897.40">
        <route edges="A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg4830" type="bg_passenger" depart="2898.00">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg4831" type="bg_passenger" depart="2898.60">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4832" type="bg_passenger" depart="2899.20">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4833" type="bg_passenger" depart="2899.80">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg4834" type="bg_passenger" depart="2900.40">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4835" type="bg_passenger" depart="2901.00">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg4836" type="bg_passenger" depart="2901.60">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4837" type="bg_passenger" depart="2902.20">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4838" type="bg_passenger" depart="2902.80">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg4839" type="bg_passenger" depart="2903.40">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4840" type="bg_passenger" depart="2904.00">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg4841" type="bg_passenger" depart="2904.60">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4842" type="bg_passenger" depart="2905.20">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4843" type="bg_passenger" depart="2905.80">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4844" type="bg_passenger" depart="2906.40">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4845" type="bg_passenger" depart="2907.00">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4846" type="bg_passenger" depart="2907.60">
        <route edges="B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg4847" type="bg_passenger" depart="2908.20">
        <route edges="A3B3 B3C3 C3D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg4848" type="bg_passenger" depart="2908.80">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4849" type="bg_passenger" depart="2909.40">
        <route edges="G5G6 G6F6 F6E6 E6E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg4850" type="bg_passenger" depart="2910.00">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4851" type="bg_passenger" depart="2910.60">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4852" type="bg_passenger" depart="2911.20">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4853" type="bg_passenger" depart="2911.80">
        <route edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4854" type="bg_passenger" depart="2912.40">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4855" type="bg_passenger" depart="2913.00">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4856" type="bg_passenger" depart="2913.60">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4857" type="bg_passenger" depart="2914.20">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4858" type="bg_passenger" depart="2914.80">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg4859" type="bg_passenger" depart="2915.40">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg4860" type="bg_passenger" depart="2916.00">
        <route edges="F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4861" type="bg_passenger" depart="2916.60">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4862" type="bg_passenger" depart="2917.20">
        <route edges="A5B5 B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4863" type="bg_passenger" depart="2917.80">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4864" type="bg_passenger" depart="2918.40">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg4865" type="bg_passenger" depart="2919.00">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg4866" type="bg_passenger" depart="2919.60">
        <route edges="F2G2 G2G3 G3G4 G4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4867" type="bg_passenger" depart="2920.20">
        <route edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg4868" type="bg_passenger" depart="2920.80">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4869" type="bg_passenger" depart="2921.40">
        <route edges="D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg4870" type="bg_passenger" depart="2922.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg4871" type="bg_passenger" depart="2922.60">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg4872" type="bg_passenger" depart="2923.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4873" type="bg_passenger" depart="2923.80">
        <route edges="B6B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4874" type="bg_passenger" depart="2924.40">
        <route edges="D4E4 E4F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg4875" type="bg_passenger" depart="2925.00">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg4876" type="bg_passenger" depart="2925.60">
        <route edges="E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg4877" type="bg_passenger" depart="2926.20">
        <route edges="F2E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg4878" type="bg_passenger" depart="2926.80">
        <route edges="G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4879" type="bg_passenger" depart="2927.40">
        <route edges="F3F2 F2F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4880" type="bg_passenger" depart="2928.00">
        <route edges="C3C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4881" type="bg_passenger" depart="2928.60">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4882" type="bg_passenger" depart="2929.20">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg4883" type="bg_passenger" depart="2929.80">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg4884" type="bg_passenger" depart="2930.40">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4885" type="bg_passenger" depart="2931.00">
        <route edges="B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg4886" type="bg_passenger" depart="2931.60">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg4887" type="bg_passenger" depart="2932.20">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4888" type="bg_passenger" depart="2932.80">
        <route edges="D1D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4889" type="bg_passenger" depart="2933.40">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4890" type="bg_passenger" depart="2934.00">
        <route edges="C2C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4891" type="bg_passenger" depart="2934.60">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg4892" type="bg_passenger" depart="2935.20">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4893" type="bg_passenger" depart="2935.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg4894" type="bg_passenger" depart="2936.40">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4895" type="bg_passenger" depart="2937.00">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4896" type="bg_passenger" depart="2937.60">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4897" type="bg_passenger" depart="2938.20">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg4898" type="bg_passenger" depart="2938.80">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg4899" type="bg_passenger" depart="2939.40">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg4900" type="bg_passenger" depart="2940.00">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg4901" type="bg_passenger" depart="2940.60">
        <route edges="B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg4902" type="bg_passenger" depart="2941.20">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg4903" type="bg_passenger" depart="2941.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4904" type="bg_passenger" depart="2942.40">
        <route edges="E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4905" type="bg_passenger" depart="2943.00">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg4906" type="bg_passenger" depart="2943.60">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg4907" type="bg_passenger" depart="2944.20">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg4908" type="bg_passenger" depart="2944.80">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg4909" type="bg_passenger" depart="2945.40">
        <route edges="D5D4 D4C4 C4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg4910" type="bg_passenger" depart="2946.00">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg4911" type="bg_passenger" depart="2946.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg4912" type="bg_passenger" depart="2947.20">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg4913" type="bg_passenger" depart="2947.80">
        <route edges="B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg4914" type="bg_passenger" depart="2948.40">
        <route edges="D1D2 D2D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4915" type="bg_passenger" depart="2949.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg4916" type="bg_passenger" depart="2949.60">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4917" type="bg_passenger" depart="2950.20">
        <route edges="C4C3 C3D3 D3E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4918" type="bg_passenger" depart="2950.80">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4919" type="bg_passenger" depart="2951.40">
        <route edges="C5C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg4920" type="bg_passenger" depart="2952.00">
        <route edges="E5E4 E4E3 E3E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg4921" type="bg_passenger" depart="2952.60">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4922" type="bg_passenger" depart="2953.20">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg4923" type="bg_passenger" depart="2953.80">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg4924" type="bg_passenger" depart="2954.40">
        <route edges="D2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4925" type="bg_passenger" depart="2955.00">
        <route edges="B2C2 C2D2 D2D3 D3D4 D4D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4926" type="bg_passenger" depart="2955.60">
        <route edges="F6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg4927" type="bg_passenger" depart="2956.20">
        <route edges="G6F6 F6F5 F5F4 F4E4"/>
    </vehicle>
    <vehicle id="bg4928" type="bg_passenger" depart="2956.80">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg4929" type="bg_passenger" depart="2957.40">
        <route edges="F3E3 E3D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg4930" type="bg_passenger" depart="2958.00">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4931" type="bg_passenger" depart="2958.60">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4932" type="bg_passenger" depart="2959.20">
        <route edges="F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4933" type="bg_passenger" depart="2959.80">
        <route edges="E2F2 F2G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4934" type="bg_passenger" depart="2960.40">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg4935" type="bg_passenger" depart="2961.00">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4936" type="bg_passenger" depart="2961.60">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg4937" type="bg_passenger" depart="2962.20">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4938" type="bg_passenger" depart="2962.80">
        <route edges="F3G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg4939" type="bg_passenger" depart="2963.40">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4940" type="bg_passenger" depart="2964.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg4941" type="bg_passenger" depart="2964.60">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg4942" type="bg_passenger" depart="2965.20">
        <route edges="G0G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg4943" type="bg_passenger" depart="2965.80">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg4944" type="bg_passenger" depart="2966.40">
        <route edges="E3F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg4945" type="bg_passenger" depart="2967.00">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4946" type="bg_passenger" depart="2967.60">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4947" type="bg_passenger" depart="2968.20">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg4948" type="bg_passenger" depart="2968.80">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg4949" type="bg_passenger" depart="2969.40">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4950" type="bg_passenger" depart="2970.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg4951" type="bg_passenger" depart="2970.60">
        <route edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg4952" type="bg_passenger" depart="2971.20">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4953" type="bg_passenger" depart="2971.80">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg4954" type="bg_passenger" depart="2972.40">
        <route edges="G4G3 G3G2 G2F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg4955" type="bg_passenger" depart="2973.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg4956" type="bg_passenger" depart="2973.60">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4957" type="bg_passenger" depart="2974.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3E3 E3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg4958" type="bg_passenger" depart="2974.80">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg4959" type="bg_passenger" depart="2975.40">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg4960" type="bg_passenger" depart="2976.00">
        <route edges="B5C5 C5D5 D5E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg4961" type="bg_passenger" depart="2976.60">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg4962" type="bg_passenger" depart="2977.20">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg4963" type="bg_passenger" depart="2977.80">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2F1 F1G1"/>
    </vehicle>
    <vehicle id="bg4964" type="bg_passenger" depart="2978.40">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg4965" type="bg_passenger" depart="2979.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg4966" type="bg_passenger" depart="2979.60">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg4967" type="bg_passenger" depart="2980.20">
        <route edges="D4D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg4968" type="bg_passenger" depart="2980.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg4969" type="bg_passenger" depart="2981.40">
        <route edges="C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg4970" type="bg_passenger" depart="2982.00">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg4971" type="bg_passenger" depart="2982.60">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg4972" type="bg_passenger" depart="2983.20">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg4973" type="bg_passenger" depart="2983.80">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg4974" type="bg_passenger" depart="2984.40">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg4975" type="bg_passenger" depart="2985.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg4976" type="bg_passenger" depart="2985.60">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg4977" type="bg_passenger" depart="2986.20">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg4978" type="bg_passenger" depart="2986.80">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg4979" type="bg_passenger" depart="2987.40">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg4980" type="bg_passenger" depart="2988.00">
        <route edges="B1B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg4981" type="bg_passenger" depart="2988.60">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg4982" type="bg_passenger" depart="2989.20">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg4983" type="bg_passenger" depart="2989.80">
        <route edges="F5E5 E5D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg4984" type="bg_passenger" depart="2990.40">
        <route edges="D6C6 C6B6 B6B5 B5B4"/>
    </vehicle>
    <vehicle id="bg4985" type="bg_passenger" depart="2991.00">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg4986" type="bg_passenger" depart="2991.60">
        <route edges="D5E5 E5F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg4987" type="bg_passenger" depart="2992.20">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg4988" type="bg_passenger" depart="2992.80">
        <route edges="B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg4989" type="bg_passenger" depart="2993.40">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg4990" type="bg_passenger" depart="2994.00">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg4991" type="bg_passenger" depart="2994.60">
        <route edges="F3F2 F2E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg4992" type="bg_passenger" depart="2995.20">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg4993" type="bg_passenger" depart="2995.80">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg4994" type="bg_passenger" depart="2996.40">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg4995" type="bg_passenger" depart="2997.00">
        <route edges="F2F3 F3F4 F4E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg4996" type="bg_passenger" depart="2997.60">
        <route edges="A5B5 B5C5 C5C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4997" type="bg_passenger" depart="2998.20">
        <route edges="A4B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg4998" type="bg_passenger" depart="2998.80">
        <route edges="F2E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg4999" type="bg_passenger" depart="2999.40">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5000" type="bg_passenger" depart="3000.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5001" type="bg_passenger" depart="3000.60">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg5002" type="bg_passenger" depart="3001.20">
        <route edges="C3C2 C2D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5003" type="bg_passenger" depart="3001.80">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5004" type="bg_passenger" depart="3002.40">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5005" type="bg_passenger" depart="3003.00">
        <route edges="E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5006" type="bg_passenger" depart="3003.60">
        <route edges="F6F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5007" type="bg_passenger" depart="3004.20">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg5008" type="bg_passenger" depart="3004.80">
        <route edges="B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg5009" type="bg_passenger" depart="3005.40">
        <route edges="A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5010" type="bg_passenger" depart="3006.00">
        <route edges="G1F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg5011" type="bg_passenger" depart="3006.60">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5012" type="bg_passenger" depart="3007.20">
        <route edges="G2G1 G1F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg5013" type="bg_passenger" depart="3007.80">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0"/>
    </vehicle>
    <vehicle id="bg5014" type="bg_passenger" depart="3008.40">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5015" type="bg_passenger" depart="3009.00">
        <route edges="A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5016" type="bg_passenger" depart="3009.60">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg5017" type="bg_passenger" depart="3010.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg5018" type="bg_passenger" depart="3010.80">
        <route edges="B4B5 B5C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg5019" type="bg_passenger" depart="3011.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg5020" type="bg_passenger" depart="3012.00">
        <route edges="C4C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg5021" type="bg_passenger" depart="3012.60">
        <route edges="C3C4 C4C5 C5C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5022" type="bg_passenger" depart="3013.20">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5023" type="bg_passenger" depart="3013.80">
        <route edges="B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg5024" type="bg_passenger" depart="3014.40">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg5025" type="bg_passenger" depart="3015.00">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg5026" type="bg_passenger" depart="3015.60">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5027" type="bg_passenger" depart="3016.20">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5028" type="bg_passenger" depart="3016.80">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5029" type="bg_passenger" depart="3017.40">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5030" type="bg_passenger" depart="3018.00">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg5031" type="bg_passenger" depart="3018.60">
        <route edges="E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg5032" type="bg_passenger" depart="3019.20">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5033" type="bg_passenger" depart="3019.80">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5034" type="bg_passenger" depart="3020.40">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5035" type="bg_passenger" depart="3021.00">
        <route edges="D5D4 D4D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5036" type="bg_passenger" depart="3021.60">
        <route edges="B6A6 A6A5 A5A4 A4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5037" type="bg_passenger" depart="3022.20">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg5038" type="bg_passenger" depart="3022.80">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg5039" type="bg_passenger" depart="3023.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5040" type="bg_passenger" depart="3024.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6"/>
    </vehicle>
    <vehicle id="bg5041" type="bg_passenger" depart="3024.60">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg5042" type="bg_passenger" depart="3025.20">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5043" type="bg_passenger" depart="3025.80">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5044" type="bg_passenger" depart="3026.40">
        <route edges="D5D4 D4D3 D3D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5045" type="bg_passenger" depart="3027.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg5046" type="bg_passenger" depart="3027.60">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5047" type="bg_passenger" depart="3028.20">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5048" type="bg_passenger" depart="3028.80">
        <route edges="A3B3 B3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5049" type="bg_passenger" depart="3029.40">
        <route edges="D5D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5050" type="bg_passenger" depart="3030.00">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5051" type="bg_passenger" depart="3030.60">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5052" type="bg_passenger" depart="3031.20">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5"/>
    </vehicle>
    <vehicle id="bg5053" type="bg_passenger" depart="3031.80">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg5054" type="bg_passenger" depart="3032.40">
        <route edges="D3E3 E3F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5055" type="bg_passenger" depart="3033.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg5056" type="bg_passenger" depart="3033.60">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5057" type="bg_passenger" depart="3034.20">
        <route edges="E4D4 D4C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg5058" type="bg_passenger" depart="3034.80">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5059" type="bg_passenger" depart="3035.40">
        <route edges="C2D2 D2D3 D3D4 D4D5 D5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg5060" type="bg_passenger" depart="3036.00">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5061" type="bg_passenger" depart="3036.60">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5062" type="bg_passenger" depart="3037.20">
        <route edges="G1G2 G2F2 F2E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg5063" type="bg_passenger" depart="3037.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5064" type="bg_passenger" depart="3038.40">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5065" type="bg_passenger" depart="3039.00">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5066" type="bg_passenger" depart="3039.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5067" type="bg_passenger" depart="3040.20">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5068" type="bg_passenger" depart="3040.80">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5069" type="bg_passenger" depart="3041.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg5070" type="bg_passenger" depart="3042.00">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5071" type="bg_passenger" depart="3042.60">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5072" type="bg_passenger" depart="3043.20">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg5073" type="bg_passenger" depart="3043.80">
        <route edges="B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5074" type="bg_passenger" depart="3044.40">
        <route edges="E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5075" type="bg_passenger" depart="3045.00">
        <route edges="D3E3 E3F3 F3G3 G3G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5076" type="bg_passenger" depart="3045.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5077" type="bg_passenger" depart="3046.20">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5078" type="bg_passenger" depart="3046.80">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg5079" type="bg_passenger" depart="3047.40">
        <route edges="C5C4 C4C3 C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5080" type="bg_passenger" depart="3048.00">
        <route edges="G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5081" type="bg_passenger" depart="3048.60">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5082" type="bg_passenger" depart="3049.20">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg5083" type="bg_passenger" depart="3049.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg5084" type="bg_passenger" depart="3050.40">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5085" type="bg_passenger" depart="3051.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5086" type="bg_passenger" depart="3051.60">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2F2"/>
    </vehicle>
    <vehicle id="bg5087" type="bg_passenger" depart="3052.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5088" type="bg_passenger" depart="3052.80">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg5089" type="bg_passenger" depart="3053.40">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5090" type="bg_passenger" depart="3054.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg5091" type="bg_passenger" depart="3054.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg5092" type="bg_passenger" depart="3055.20">
        <route edges="E4E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5093" type="bg_passenger" depart="3055.80">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5094" type="bg_passenger" depart="3056.40">
        <route edges="B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5095" type="bg_passenger" depart="3057.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5096" type="bg_passenger" depart="3057.60">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5097" type="bg_passenger" depart="3058.20">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4E4"/>
    </vehicle>
    <vehicle id="bg5098" type="bg_passenger" depart="3058.80">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg5099" type="bg_passenger" depart="3059.40">
        <route edges="B3B2 B2A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6"/>
    </vehicle>
    <vehicle id="bg5100" type="bg_passenger" depart="3060.00">
        <route edges="E2F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5101" type="bg_passenger" depart="3060.60">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg5102" type="bg_passenger" depart="3061.20">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5103" type="bg_passenger" depart="3061.80">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg5104" type="bg_passenger" depart="3062.40">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg5105" type="bg_passenger" depart="3063.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5106" type="bg_passenger" depart="3063.60">
        <route edges="G3F3 F3E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg5107" type="bg_passenger" depart="3064.20">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg5108" type="bg_passenger" depart="3064.80">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5109" type="bg_passenger" depart="3065.40">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5110" type="bg_passenger" depart="3066.00">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5111" type="bg_passenger" depart="3066.60">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5112" type="bg_passenger" depart="3067.20">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5113" type="bg_passenger" depart="3067.80">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5114" type="bg_passenger" depart="3068.40">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5115" type="bg_passenger" depart="3069.00">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4A5"/>
    </vehicle>
    <vehicle id="bg5116" type="bg_passenger" depart="3069.60">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg5117" type="bg_passenger" depart="3070.20">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg5118" type="bg_passenger" depart="3070.80">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5119" type="bg_passenger" depart="3071.40">
        <route edges="B2B3 B3B4 B4B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5120" type="bg_passenger" depart="3072.00">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg5121" type="bg_passenger" depart="3072.60">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg5122" type="bg_passenger" depart="3073.20">
        <route edges="F2G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5123" type="bg_passenger" depart="3073.80">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5124" type="bg_passenger" depart="3074.40">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5125" type="bg_passenger" depart="3075.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg5126" type="bg_passenger" depart="3075.60">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5127" type="bg_passenger" depart="3076.20">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5128" type="bg_passenger" depart="3076.80">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg5129" type="bg_passenger" depart="3077.40">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg5130" type="bg_passenger" depart="3078.00">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5131" type="bg_passenger" depart="3078.60">
        <route edges="E5E4 E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5132" type="bg_passenger" depart="3079.20">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5133" type="bg_passenger" depart="3079.80">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg5134" type="bg_passenger" depart="3080.40">
        <route edges="C5C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg5135" type="bg_passenger" depart="3081.00">
        <route edges="F0G0 G0G1 G1G2 G2F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5136" type="bg_passenger" depart="3081.60">
        <route edges="C1C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5137" type="bg_passenger" depart="3082.20">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg5138" type="bg_passenger" depart="3082.80">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg5139" type="bg_passenger" depart="3083.40">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5140" type="bg_passenger" depart="3084.00">
        <route edges="C4B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5141" type="bg_passenger" depart="3084.60">
        <route edges="F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5142" type="bg_passenger" depart="3085.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5143" type="bg_passenger" depart="3085.80">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg5144" type="bg_passenger" depart="3086.40">
        <route edges="G5F5 F5E5 E5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg5145" type="bg_passenger" depart="3087.00">
        <route edges="C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5146" type="bg_passenger" depart="3087.60">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5147" type="bg_passenger" depart="3088.20">
        <route edges="B6B5 B5C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5148" type="bg_passenger" depart="3088.80">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5149" type="bg_passenger" depart="3089.40">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg5150" type="bg_passenger" depart="3090.00">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5151" type="bg_passenger" depart="3090.60">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg5152" type="bg_passenger" depart="3091.20">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5153" type="bg_passenger" depart="3091.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5154" type="bg_passenger" depart="3092.40">
        <route edges="B4C4 C4C3 C3C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5155" type="bg_passenger" depart="3093.00">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5156" type="bg_passenger" depart="3093.60">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg5157" type="bg_passenger" depart="3094.20">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5158" type="bg_passenger" depart="3094.80">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5159" type="bg_passenger" depart="3095.40">
        <route edges="C3D3 D3E3 E3F3 F3G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5160" type="bg_passenger" depart="3096.00">
        <route edges="G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5161" type="bg_passenger" depart="3096.60">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg5162" type="bg_passenger" depart="3097.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5163" type="bg_passenger" depart="3097.80">
        <route edges="A5B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5164" type="bg_passenger" depart="3098.40">
        <route edges="E6E5 E5E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5165" type="bg_passenger" depart="3099.00">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg5166" type="bg_passenger" depart="3099.60">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5167" type="bg_passenger" depart="3100.20">
        <route edges="F2G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5168" type="bg_passenger" depart="3100.80">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg5169" type="bg_passenger" depart="3101.40">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4"/>
    </vehicle>
    <vehicle id="bg5170" type="bg_passenger" depart="3102.00">
        <route edges="A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg5171" type="bg_passenger" depart="3102.60">
        <route edges="F1F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg5172" type="bg_passenger" depart="3103.20">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5173" type="bg_passenger" depart="3103.80">
        <route edges="D5D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5174" type="bg_passenger" depart="3104.40">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5175" type="bg_passenger" depart="3105.00">
        <route edges="C3D3 D3D4 D4D5 D5D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5176" type="bg_passenger" depart="3105.60">
        <route edges="F2F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5177" type="bg_passenger" depart="3106.20">
        <route edges="D3E3 E3F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5178" type="bg_passenger" depart="3106.80">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5179" type="bg_passenger" depart="3107.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5180" type="bg_passenger" depart="3108.00">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5181" type="bg_passenger" depart="3108.60">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5182" type="bg_passenger" depart="3109.20">
        <route edges="F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5183" type="bg_passenger" depart="3109.80">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5184" type="bg_passenger" depart="3110.40">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5185" type="bg_passenger" depart="3111.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5186" type="bg_passenger" depart="3111.60">
        <route edges="E6F6 F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5187" type="bg_passenger" depart="3112.20">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    </vehicle>
    <vehicle id="bg5188" type="bg_passenger" depart="3112.80">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5189" type="bg_passenger" depart="3113.40">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5190" type="bg_passenger" depart="3114.00">
        <route edges="F1F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5191" type="bg_passenger" depart="3114.60">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg5192" type="bg_passenger" depart="3115.20">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg5193" type="bg_passenger" depart="3115.80">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5194" type="bg_passenger" depart="3116.40">
        <route edges="E0F0 F0F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5195" type="bg_passenger" depart="3117.00">
        <route edges="E5E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5196" type="bg_passenger" depart="3117.60">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5197" type="bg_passenger" depart="3118.20">
        <route edges="F4F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5198" type="bg_passenger" depart="3118.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5199" type="bg_passenger" depart="3119.40">
        <route edges="E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg5200" type="bg_passenger" depart="3120.00">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5201" type="bg_passenger" depart="3120.60">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5202" type="bg_passenger" depart="3121.20">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4A4"/>
    </vehicle>
    <vehicle id="bg5203" type="bg_passenger" depart="3121.80">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg5204" type="bg_passenger" depart="3122.40">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5205" type="bg_passenger" depart="3123.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5206" type="bg_passenger" depart="3123.60">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5207" type="bg_passenger" depart="3124.20">
        <route edges="C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg5208" type="bg_passenger" depart="3124.80">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg5209" type="bg_passenger" depart="3125.40">
        <route edges="D3D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5210" type="bg_passenger" depart="3126.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5211" type="bg_passenger" depart="3126.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg5212" type="bg_passenger" depart="3127.20">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5213" type="bg_passenger" depart="3127.80">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg5214" type="bg_passenger" depart="3128.40">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5215" type="bg_passenger" depart="3129.00">
        <route edges="D3E3 E3F3 F3G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5216" type="bg_passenger" depart="3129.60">
        <route edges="C3D3 D3D4 D4D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5217" type="bg_passenger" depart="3130.20">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5218" type="bg_passenger" depart="3130.80">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5219" type="bg_passenger" depart="3131.40">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5220" type="bg_passenger" depart="3132.00">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3F3 F3G3"/>
    </vehicle>
    <vehicle id="bg5221" type="bg_passenger" depart="3132.60">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5222" type="bg_passenger" depart="3133.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg5223" type="bg_passenger" depart="3133.80">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5224" type="bg_passenger" depart="3134.40">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5225" type="bg_passenger" depart="3135.00">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5226" type="bg_passenger" depart="3135.60">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5227" type="bg_passenger" depart="3136.20">
        <route edges="D5D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg5228" type="bg_passenger" depart="3136.80">
        <route edges="B5B6 B6C6 C6C5 C5C4 C4C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5229" type="bg_passenger" depart="3137.40">
        <route edges="D4E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5230" type="bg_passenger" depart="3138.00">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5231" type="bg_passenger" depart="3138.60">
        <route edges="G0G1 G1F1 F1E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5232" type="bg_passenger" depart="3139.20">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5233" type="bg_passenger" depart="3139.80">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5234" type="bg_passenger" depart="3140.40">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5235" type="bg_passenger" depart="3141.00">
        <route edges="B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg5236" type="bg_passenger" depart="3141.60">
        <route edges="F1E1 E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5237" type="bg_passenger" depart="3142.20">
        <route edges="E4F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg5238" type="bg_passenger" depart="3142.80">
        <route edges="F0F1 F1F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5239" type="bg_passenger" depart="3143.40">
        <route edges="C1C2 C2D2 D2E2 E2F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg5240" type="bg_passenger" depart="3144.00">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg5241" type="bg_passenger" depart="3144.60">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5242" type="bg_passenger" depart="3145.20">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5243" type="bg_passenger" depart="3145.80">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5244" type="bg_passenger" depart="3146.40">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5245" type="bg_passenger" depart="3147.00">
        <route edges="A6A5 A5A4 A4A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg5246" type="bg_passenger" depart="3147.60">
        <route edges="F1F2 F2F3 F3F4 F4F5 F5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5247" type="bg_passenger" depart="3148.20">
        <route edges="B3B4 B4B5 B5C5 C5D5 D5E5"/>
    </vehicle>
    <vehicle id="bg5248" type="bg_passenger" depart="3148.80">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5249" type="bg_passenger" depart="3149.40">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5250" type="bg_passenger" depart="3150.00">
        <route edges="F5G5 G5G4 G4F4 F4E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg5251" type="bg_passenger" depart="3150.60">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5252" type="bg_passenger" depart="3151.20">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5253" type="bg_passenger" depart="3151.80">
        <route edges="A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5254" type="bg_passenger" depart="3152.40">
        <route edges="F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5255" type="bg_passenger" depart="3153.00">
        <route edges="F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg5256" type="bg_passenger" depart="3153.60">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5257" type="bg_passenger" depart="3154.20">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5258" type="bg_passenger" depart="3154.80">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5259" type="bg_passenger" depart="3155.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5260" type="bg_passenger" depart="3156.00">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5261" type="bg_passenger" depart="3156.60">
        <route edges="F3G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5262" type="bg_passenger" depart="3157.20">
        <route edges="F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg5263" type="bg_passenger" depart="3157.80">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5264" type="bg_passenger" depart="3158.40">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5265" type="bg_passenger" depart="3159.00">
        <route edges="G1G0 G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5266" type="bg_passenger" depart="3159.60">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg5267" type="bg_passenger" depart="3160.20">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5268" type="bg_passenger" depart="3160.80">
        <route edges="A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5269" type="bg_passenger" depart="3161.40">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg5270" type="bg_passenger" depart="3162.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg5271" type="bg_passenger" depart="3162.60">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg5272" type="bg_passenger" depart="3163.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg5273" type="bg_passenger" depart="3163.80">
        <route edges="C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5274" type="bg_passenger" depart="3164.40">
        <route edges="C2D2 D2E2 E2F2 F2F3 F3F4 F4F5 F5F6 F6E6"/>
    </vehicle>
    <vehicle id="bg5275" type="bg_passenger" depart="3165.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5276" type="bg_passenger" depart="3165.60">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5277" type="bg_passenger" depart="3166.20">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5278" type="bg_passenger" depart="3166.80">
        <route edges="A2A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg5279" type="bg_passenger" depart="3167.40">
        <route edges="G5F5 F5E5 E5D5 D5D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5280" type="bg_passenger" depart="3168.00">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg5281" type="bg_passenger" depart="3168.60">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg5282" type="bg_passenger" depart="3169.20">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg5283" type="bg_passenger" depart="3169.80">
        <route edges="B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5284" type="bg_passenger" depart="3170.40">
        <route edges="D4D3 D3E3 E3E4 E4E5 E5E6 E6F6"/>
    </vehicle>
    <vehicle id="bg5285" type="bg_passenger" depart="3171.00">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4B4"/>
    </vehicle>
    <vehicle id="bg5286" type="bg_passenger" depart="3171.60">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5287" type="bg_passenger" depart="3172.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5288" type="bg_passenger" depart="3172.80">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5C6"/>
    </vehicle>
    <vehicle id="bg5289" type="bg_passenger" depart="3173.40">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5290" type="bg_passenger" depart="3174.00">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg5291" type="bg_passenger" depart="3174.60">
        <route edges="E1F1 F1F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5292" type="bg_passenger" depart="3175.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg5293" type="bg_passenger" depart="3175.80">
        <route edges="C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5294" type="bg_passenger" depart="3176.40">
        <route edges="G4F4 F4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5295" type="bg_passenger" depart="3177.00">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5296" type="bg_passenger" depart="3177.60">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5297" type="bg_passenger" depart="3178.20">
        <route edges="F0F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg5298" type="bg_passenger" depart="3178.80">
        <route edges="D2E2 E2E3 E3E4 E4E5 E5D5"/>
    </vehicle>
    <vehicle id="bg5299" type="bg_passenger" depart="3179.40">
        <route edges="C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5300" type="bg_passenger" depart="3180.00">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5301" type="bg_passenger" depart="3180.60">
        <route edges="D2C2 C2B2 B2A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5302" type="bg_passenger" depart="3181.20">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5303" type="bg_passenger" depart="3181.80">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5304" type="bg_passenger" depart="3182.40">
        <route edges="G6G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5305" type="bg_passenger" depart="3183.00">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4G4 G4G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5306" type="bg_passenger" depart="3183.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5307" type="bg_passenger" depart="3184.20">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0"/>
    </vehicle>
    <vehicle id="bg5308" type="bg_passenger" depart="3184.80">
        <route edges="F5F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg5309" type="bg_passenger" depart="3185.40">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5310" type="bg_passenger" depart="3186.00">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg5311" type="bg_passenger" depart="3186.60">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5312" type="bg_passenger" depart="3187.20">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg5313" type="bg_passenger" depart="3187.80">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5314" type="bg_passenger" depart="3188.40">
        <route edges="C5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg5315" type="bg_passenger" depart="3189.00">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5316" type="bg_passenger" depart="3189.60">
        <route edges="D6E6 E6E5 E5E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg5317" type="bg_passenger" depart="3190.20">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg5318" type="bg_passenger" depart="3190.80">
        <route edges="F2F3 F3F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg5319" type="bg_passenger" depart="3191.40">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5320" type="bg_passenger" depart="3192.00">
        <route edges="B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg5321" type="bg_passenger" depart="3192.60">
        <route edges="C6C5 C5D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5322" type="bg_passenger" depart="3193.20">
        <route edges="G2G1 G1F1 F1E1 E1E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg5323" type="bg_passenger" depart="3193.80">
        <route edges="F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5324" type="bg_passenger" depart="3194.40">
        <route edges="C5C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg5325" type="bg_passenger" depart="3195.00">
        <route edges="A5B5 B5C5 C5D5 D5D4 D4D3"/>
    </vehicle>
    <vehicle id="bg5326" type="bg_passenger" depart="3195.60">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg5327" type="bg_passenger" depart="3196.20">
        <route edges="G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5328" type="bg_passenger" depart="3196.80">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5329" type="bg_passenger" depart="3197.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5330" type="bg_passenger" depart="3198.00">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5331" type="bg_passenger" depart="3198.60">
        <route edges="E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5332" type="bg_passenger" depart="3199.20">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5333" type="bg_passenger" depart="3199.80">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5334" type="bg_passenger" depart="3200.40">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5335" type="bg_passenger" depart="3201.00">
        <route edges="G5F5 F5E5 E5E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg5336" type="bg_passenger" depart="3201.60">
        <route edges="E5F5 F5F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5337" type="bg_passenger" depart="3202.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5338" type="bg_passenger" depart="3202.80">
        <route edges="D5C5 C5C4 C4C3 C3D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg5339" type="bg_passenger" depart="3203.40">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5340" type="bg_passenger" depart="3204.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5341" type="bg_passenger" depart="3204.60">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg5342" type="bg_passenger" depart="3205.20">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5343" type="bg_passenger" depart="3205.80">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5344" type="bg_passenger" depart="3206.40">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg5345" type="bg_passenger" depart="3207.00">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg5346" type="bg_passenger" depart="3207.60">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5347" type="bg_passenger" depart="3208.20">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4C4"/>
    </vehicle>
    <vehicle id="bg5348" type="bg_passenger" depart="3208.80">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg5349" type="bg_passenger" depart="3209.40">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5350" type="bg_passenger" depart="3210.00">
        <route edges="C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5351" type="bg_passenger" depart="3210.60">
        <route edges="F3G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg5352" type="bg_passenger" depart="3211.20">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5353" type="bg_passenger" depart="3211.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5354" type="bg_passenger" depart="3212.40">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5355" type="bg_passenger" depart="3213.00">
        <route edges="F5F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg5356" type="bg_passenger" depart="3213.60">
        <route edges="A1B1 B1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg5357" type="bg_passenger" depart="3214.20">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg5358" type="bg_passenger" depart="3214.80">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg5359" type="bg_passenger" depart="3215.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5360" type="bg_passenger" depart="3216.00">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5361" type="bg_passenger" depart="3216.60">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5362" type="bg_passenger" depart="3217.20">
        <route edges="B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5363" type="bg_passenger" depart="3217.80">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5364" type="bg_passenger" depart="3218.40">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5365" type="bg_passenger" depart="3219.00">
        <route edges="F5G5 G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg5366" type="bg_passenger" depart="3219.60">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5367" type="bg_passenger" depart="3220.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5368" type="bg_passenger" depart="3220.80">
        <route edges="F0E0 E0E1 E1E2 E2E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg5369" type="bg_passenger" depart="3221.40">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5370" type="bg_passenger" depart="3222.00">
        <route edges="D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5371" type="bg_passenger" depart="3222.60">
        <route edges="F0F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5372" type="bg_passenger" depart="3223.20">
        <route edges="D6E6 E6E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5373" type="bg_passenger" depart="3223.80">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg5374" type="bg_passenger" depart="3224.40">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5375" type="bg_passenger" depart="3225.00">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5376" type="bg_passenger" depart="3225.60">
        <route edges="B3C3 C3C4 C4C5 C5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5377" type="bg_passenger" depart="3226.20">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5378" type="bg_passenger" depart="3226.80">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5379" type="bg_passenger" depart="3227.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5380" type="bg_passenger" depart="3228.00">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5381" type="bg_passenger" depart="3228.60">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5382" type="bg_passenger" depart="3229.20">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5383" type="bg_passenger" depart="3229.80">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5384" type="bg_passenger" depart="3230.40">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5385" type="bg_passenger" depart="3231.00">
        <route edges="F5E5 E5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5386" type="bg_passenger" depart="3231.60">
        <route edges="F3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5387" type="bg_passenger" depart="3232.20">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5388" type="bg_passenger" depart="3232.80">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5389" type="bg_passenger" depart="3233.40">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5390" type="bg_passenger" depart="3234.00">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg5391" type="bg_passenger" depart="3234.60">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg5392" type="bg_passenger" depart="3235.20">
        <route edges="B5C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5393" type="bg_passenger" depart="3235.80">
        <route edges="D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5394" type="bg_passenger" depart="3236.40">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg5395" type="bg_passenger" depart="3237.00">
        <route edges="C2C1 C1D1 D1E1 E1F1 F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5396" type="bg_passenger" depart="3237.60">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5397" type="bg_passenger" depart="3238.20">
        <route edges="B6C6 C6C5 C5C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5398" type="bg_passenger" depart="3238.80">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg5399" type="bg_passenger" depart="3239.40">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5400" type="bg_passenger" depart="3240.00">
        <route edges="G3G2 G2G1 G1G0 G0F0 F0E0 E0D0"/>
    </vehicle>
    <vehicle id="bg5401" type="bg_passenger" depart="3240.60">
        <route edges="D5D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5402" type="bg_passenger" depart="3241.20">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5403" type="bg_passenger" depart="3241.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5404" type="bg_passenger" depart="3242.40">
        <route edges="C5C4 C4D4 D4E4 E4F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5405" type="bg_passenger" depart="3243.00">
        <route edges="C2C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5406" type="bg_passenger" depart="3243.60">
        <route edges="C5C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg5407" type="bg_passenger" depart="3244.20">
        <route edges="D3D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg5408" type="bg_passenger" depart="3244.80">
        <route edges="F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5409" type="bg_passenger" depart="3245.40">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5410" type="bg_passenger" depart="3246.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2F2"/>
    </vehicle>
    <vehicle id="bg5411" type="bg_passenger" depart="3246.60">
        <route edges="F3F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5412" type="bg_passenger" depart="3247.20">
        <route edges="D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5413" type="bg_passenger" depart="3247.80">
        <route edges="D3E3 E3F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5414" type="bg_passenger" depart="3248.40">
        <route edges="E6E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5415" type="bg_passenger" depart="3249.00">
        <route edges="F2F3 F3E3 E3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5416" type="bg_passenger" depart="3249.60">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5417" type="bg_passenger" depart="3250.20">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg5418" type="bg_passenger" depart="3250.80">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg5419" type="bg_passenger" depart="3251.40">
        <route edges="D5D4 D4D3 D3E3 E3F3 F3G3 G3G2 G2F2"/>
    </vehicle>
    <vehicle id="bg5420" type="bg_passenger" depart="3252.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5421" type="bg_passenger" depart="3252.60">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5422" type="bg_passenger" depart="3253.20">
        <route edges="A5A6 A6B6 B6C6 C6C5 C5C4 C4C3 C3D3"/>
    </vehicle>
    <vehicle id="bg5423" type="bg_passenger" depart="3253.80">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5424" type="bg_passenger" depart="3254.40">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5425" type="bg_passenger" depart="3255.00">
        <route edges="D1D2 D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5426" type="bg_passenger" depart="3255.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5427" type="bg_passenger" depart="3256.20">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5428" type="bg_passenger" depart="3256.80">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5429" type="bg_passenger" depart="3257.40">
        <route edges="B5B4 B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5430" type="bg_passenger" depart="3258.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1F1 F1F2"/>
    </vehicle>
    <vehicle id="bg5431" type="bg_passenger" depart="3258.60">
        <route edges="B5B4 B4B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg5432" type="bg_passenger" depart="3259.20">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5433" type="bg_passenger" depart="3259.80">
        <route edges="B6C6 C6D6 D6D5 D5D4"/>
    </vehicle>
    <vehicle id="bg5434" type="bg_passenger" depart="3260.40">
        <route edges="A4A5 A5B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5435" type="bg_passenger" depart="3261.00">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5436" type="bg_passenger" depart="3261.60">
        <route edges="B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5437" type="bg_passenger" depart="3262.20">
        <route edges="G4G5 G5F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg5438" type="bg_passenger" depart="3262.80">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5"/>
    </vehicle>
    <vehicle id="bg5439" type="bg_passenger" depart="3263.40">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5440" type="bg_passenger" depart="3264.00">
        <route edges="C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5441" type="bg_passenger" depart="3264.60">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F5 F5G5"/>
    </vehicle>
    <vehicle id="bg5442" type="bg_passenger" depart="3265.20">
        <route edges="F1E1 E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5443" type="bg_passenger" depart="3265.80">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5444" type="bg_passenger" depart="3266.40">
        <route edges="B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg5445" type="bg_passenger" depart="3267.00">
        <route edges="A4A5 A5B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg5446" type="bg_passenger" depart="3267.60">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5447" type="bg_passenger" depart="3268.20">
        <route edges="F0F1 F1F2 F2F3 F3F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5448" type="bg_passenger" depart="3268.80">
        <route edges="G1G0 G0F0 F0F1 F1F2 F2F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg5449" type="bg_passenger" depart="3269.40">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg5450" type="bg_passenger" depart="3270.00">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg5451" type="bg_passenger" depart="3270.60">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5452" type="bg_passenger" depart="3271.20">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg5453" type="bg_passenger" depart="3271.80">
        <route edges="C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg5454" type="bg_passenger" depart="3272.40">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5455" type="bg_passenger" depart="3273.00">
        <route edges="B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5456" type="bg_passenger" depart="3273.60">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5457" type="bg_passenger" depart="3274.20">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6"/>
    </vehicle>
    <vehicle id="bg5458" type="bg_passenger" depart="3274.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5459" type="bg_passenger" depart="3275.40">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5460" type="bg_passenger" depart="3276.00">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5461" type="bg_passenger" depart="3276.60">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5462" type="bg_passenger" depart="3277.20">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5463" type="bg_passenger" depart="3277.80">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5464" type="bg_passenger" depart="3278.40">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5465" type="bg_passenger" depart="3279.00">
        <route edges="A5B5 B5C5 C5D5 D5E5 E5E6"/>
    </vehicle>
    <vehicle id="bg5466" type="bg_passenger" depart="3279.60">
        <route edges="D4D5 D5E5 E5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg5467" type="bg_passenger" depart="3280.20">
        <route edges="F2E2 E2D2 D2C2 C2C3 C3C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5468" type="bg_passenger" depart="3280.80">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg5469" type="bg_passenger" depart="3281.40">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4B5 B5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg5470" type="bg_passenger" depart="3282.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5471" type="bg_passenger" depart="3282.60">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5472" type="bg_passenger" depart="3283.20">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5473" type="bg_passenger" depart="3283.80">
        <route edges="B1B2 B2B3 B3B4 B4B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5474" type="bg_passenger" depart="3284.40">
        <route edges="E4E5 E5E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5475" type="bg_passenger" depart="3285.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg5476" type="bg_passenger" depart="3285.60">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg5477" type="bg_passenger" depart="3286.20">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5478" type="bg_passenger" depart="3286.80">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5479" type="bg_passenger" depart="3287.40">
        <route edges="E2F2 F2F3 F3F4 F4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg5480" type="bg_passenger" depart="3288.00">
        <route edges="A5A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg5481" type="bg_passenger" depart="3288.60">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5482" type="bg_passenger" depart="3289.20">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5483" type="bg_passenger" depart="3289.80">
        <route edges="E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5484" type="bg_passenger" depart="3290.40">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4C5 C5B5 B5A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5485" type="bg_passenger" depart="3291.00">
        <route edges="G0F0 F0F1 F1F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5486" type="bg_passenger" depart="3291.60">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5487" type="bg_passenger" depart="3292.20">
        <route edges="A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5488" type="bg_passenger" depart="3292.80">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg5489" type="bg_passenger" depart="3293.40">
        <route edges="D2E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg5490" type="bg_passenger" depart="3294.00">
        <route edges="C1D1 D1E1 E1F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5491" type="bg_passenger" depart="3294.60">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5492" type="bg_passenger" depart="3295.20">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5493" type="bg_passenger" depart="3295.80">
        <route edges="E5D5 D5C5 C5B5 B5B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5494" type="bg_passenger" depart="3296.40">
        <route edges="F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5495" type="bg_passenger" depart="3297.00">
        <route edges="E4F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5496" type="bg_passenger" depart="3297.60">
        <route edges="C2D2 D2E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5497" type="bg_passenger" depart="3298.20">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5498" type="bg_passenger" depart="3298.80">
        <route edges="E1F1 F1F2 F2F3 F3G3"/>
    </vehicle>
    <vehicle id="bg5499" type="bg_passenger" depart="3299.40">
        <route edges="C5C4 C4C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5500" type="bg_passenger" depart="3300.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg5501" type="bg_passenger" depart="3300.60">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg5502" type="bg_passenger" depart="3301.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5503" type="bg_passenger" depart="3301.80">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5504" type="bg_passenger" depart="3302.40">
        <route edges="C3C4 C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5505" type="bg_passenger" depart="3303.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5506" type="bg_passenger" depart="3303.60">
        <route edges="G0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5507" type="bg_passenger" depart="3304.20">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg5508" type="bg_passenger" depart="3304.80">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5509" type="bg_passenger" depart="3305.40">
        <route edges="F3F4 F4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5510" type="bg_passenger" depart="3306.00">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5511" type="bg_passenger" depart="3306.60">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5512" type="bg_passenger" depart="3307.20">
        <route edges="A6B6 B6B5 B5B4 B4B3"/>
    </vehicle>
    <vehicle id="bg5513" type="bg_passenger" depart="3307.80">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5514" type="bg_passenger" depart="3308.40">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg5515" type="bg_passenger" depart="3309.00">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg5516" type="bg_passenger" depart="3309.60">
        <route edges="F6G6 G6G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5517" type="bg_passenger" depart="3310.20">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5518" type="bg_passenger" depart="3310.80">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg5519" type="bg_passenger" depart="3311.40">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg5520" type="bg_passenger" depart="3312.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5521" type="bg_passenger" depart="3312.60">
        <route edges="E1E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg5522" type="bg_passenger" depart="3313.20">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5523" type="bg_passenger" depart="3313.80">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5524" type="bg_passenger" depart="3314.40">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5525" type="bg_passenger" depart="3315.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5526" type="bg_passenger" depart="3315.60">
        <route edges="E1E2 E2E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg5527" type="bg_passenger" depart="3316.20">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5528" type="bg_passenger" depart="3316.80">
        <route edges="C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5529" type="bg_passenger" depart="3317.40">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg5530" type="bg_passenger" depart="3318.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5531" type="bg_passenger" depart="3318.60">
        <route edges="A3B3 B3C3 C3C4 C4C5 C5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg5532" type="bg_passenger" depart="3319.20">
        <route edges="E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5533" type="bg_passenger" depart="3319.80">
        <route edges="G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5534" type="bg_passenger" depart="3320.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5535" type="bg_passenger" depart="3321.00">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5536" type="bg_passenger" depart="3321.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5537" type="bg_passenger" depart="3322.20">
        <route edges="G2G1 G1F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5538" type="bg_passenger" depart="3322.80">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg5539" type="bg_passenger" depart="3323.40">
        <route edges="D1C1 C1C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5540" type="bg_passenger" depart="3324.00">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5541" type="bg_passenger" depart="3324.60">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg5542" type="bg_passenger" depart="3325.20">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5543" type="bg_passenger" depart="3325.80">
        <route edges="E4F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5B4"/>
    </vehicle>
    <vehicle id="bg5544" type="bg_passenger" depart="3326.40">
        <route edges="B5A5 A5A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5545" type="bg_passenger" depart="3327.00">
        <route edges="F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5546" type="bg_passenger" depart="3327.60">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5547" type="bg_passenger" depart="3328.20">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg5548" type="bg_passenger" depart="3328.80">
        <route edges="C2D2 D2E2 E2F2 F2G2 G2G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5549" type="bg_passenger" depart="3329.40">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg5550" type="bg_passenger" depart="3330.00">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5551" type="bg_passenger" depart="3330.60">
        <route edges="E2F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg5552" type="bg_passenger" depart="3331.20">
        <route edges="A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5553" type="bg_passenger" depart="3331.80">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5554" type="bg_passenger" depart="3332.40">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg5555" type="bg_passenger" depart="3333.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5556" type="bg_passenger" depart="3333.60">
        <route edges="B5B6 B6C6 C6D6 D6D5 D5D4 D4E4 E4E5"/>
    </vehicle>
    <vehicle id="bg5557" type="bg_passenger" depart="3334.20">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg5558" type="bg_passenger" depart="3334.80">
        <route edges="G3F3 F3F2 F2F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5559" type="bg_passenger" depart="3335.40">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5560" type="bg_passenger" depart="3336.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5561" type="bg_passenger" depart="3336.60">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5"/>
    </vehicle>
    <vehicle id="bg5562" type="bg_passenger" depart="3337.20">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5563" type="bg_passenger" depart="3337.80">
        <route edges="D5E5 E5F5 F5F4 F4F3 F3G3"/>
    </vehicle>
    <vehicle id="bg5564" type="bg_passenger" depart="3338.40">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5565" type="bg_passenger" depart="3339.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5566" type="bg_passenger" depart="3339.60">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5567" type="bg_passenger" depart="3340.20">
        <route edges="E6D6 D6D5 D5D4 D4D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5568" type="bg_passenger" depart="3340.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5569" type="bg_passenger" depart="3341.40">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5570" type="bg_passenger" depart="3342.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5571" type="bg_passenger" depart="3342.60">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5572" type="bg_passenger" depart="3343.20">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5573" type="bg_passenger" depart="3343.80">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5574" type="bg_passenger" depart="3344.40">
        <route edges="D6E6 E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5575" type="bg_passenger" depart="3345.00">
        <route edges="G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5576" type="bg_passenger" depart="3345.60">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5577" type="bg_passenger" depart="3346.20">
        <route edges="E0F0 F0G0 G0G1 G1G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5578" type="bg_passenger" depart="3346.80">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5579" type="bg_passenger" depart="3347.40">
        <route edges="F3F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5C5 C5C4"/>
    </vehicle>
    <vehicle id="bg5580" type="bg_passenger" depart="3348.00">
        <route edges="D1D2 D2D3 D3E3 E3F3 F3G3 G3G4 G4F4"/>
    </vehicle>
    <vehicle id="bg5581" type="bg_passenger" depart="3348.60">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5582" type="bg_passenger" depart="3349.20">
        <route edges="D5D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg5583" type="bg_passenger" depart="3349.80">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5584" type="bg_passenger" depart="3350.40">
        <route edges="G2G3 G3G4 G4G5 G5G6 G6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg5585" type="bg_passenger" depart="3351.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5586" type="bg_passenger" depart="3351.60">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5587" type="bg_passenger" depart="3352.20">
        <route edges="F1G1 G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5588" type="bg_passenger" depart="3352.80">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5589" type="bg_passenger" depart="3353.40">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5590" type="bg_passenger" depart="3354.00">
        <route edges="C1C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg5591" type="bg_passenger" depart="3354.60">
        <route edges="F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5592" type="bg_passenger" depart="3355.20">
        <route edges="G4F4 F4E4 E4D4 D4C4 C4B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5593" type="bg_passenger" depart="3355.80">
        <route edges="C2D2 D2E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5594" type="bg_passenger" depart="3356.40">
        <route edges="F4G4 G4G3 G3F3 F3E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg5595" type="bg_passenger" depart="3357.00">
        <route edges="F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5596" type="bg_passenger" depart="3357.60">
        <route edges="F5E5 E5D5 D5C5 C5B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg5597" type="bg_passenger" depart="3358.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5598" type="bg_passenger" depart="3358.80">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5599" type="bg_passenger" depart="3359.40">
        <route edges="G5F5 F5E5 E5D5 D5C5 C5B5 B5B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5600" type="bg_passenger" depart="3360.00">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5601" type="bg_passenger" depart="3360.60">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg5602" type="bg_passenger" depart="3361.20">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5603" type="bg_passenger" depart="3361.80">
        <route edges="F2G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5604" type="bg_passenger" depart="3362.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg5605" type="bg_passenger" depart="3363.00">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5606" type="bg_passenger" depart="3363.60">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5607" type="bg_passenger" depart="3364.20">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg5608" type="bg_passenger" depart="3364.80">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5609" type="bg_passenger" depart="3365.40">
        <route edges="F0F1 F1F2 F2F3 F3E3"/>
    </vehicle>
    <vehicle id="bg5610" type="bg_passenger" depart="3366.00">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5611" type="bg_passenger" depart="3366.60">
        <route edges="E5D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg5612" type="bg_passenger" depart="3367.20">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg5613" type="bg_passenger" depart="3367.80">
        <route edges="E5E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5614" type="bg_passenger" depart="3368.40">
        <route edges="F2E2 E2D2 D2D3 D3D4 D4D5 D5D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5615" type="bg_passenger" depart="3369.00">
        <route edges="F6F5 F5F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5616" type="bg_passenger" depart="3369.60">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5617" type="bg_passenger" depart="3370.20">
        <route edges="F1F0 F0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5618" type="bg_passenger" depart="3370.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg5619" type="bg_passenger" depart="3371.40">
        <route edges="E0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5620" type="bg_passenger" depart="3372.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0F1 F1G1"/>
    </vehicle>
    <vehicle id="bg5621" type="bg_passenger" depart="3372.60">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5622" type="bg_passenger" depart="3373.20">
        <route edges="B6A6 A6A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg5623" type="bg_passenger" depart="3373.80">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5624" type="bg_passenger" depart="3374.40">
        <route edges="F5F6 F6E6 E6E5 E5E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg5625" type="bg_passenger" depart="3375.00">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg5626" type="bg_passenger" depart="3375.60">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5627" type="bg_passenger" depart="3376.20">
        <route edges="B5A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5E6"/>
    </vehicle>
    <vehicle id="bg5628" type="bg_passenger" depart="3376.80">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5629" type="bg_passenger" depart="3377.40">
        <route edges="B4A4 A4A5 A5B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5630" type="bg_passenger" depart="3378.00">
        <route edges="G4G5 G5F5 F5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5631" type="bg_passenger" depart="3378.60">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5632" type="bg_passenger" depart="3379.20">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5633" type="bg_passenger" depart="3379.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5634" type="bg_passenger" depart="3380.40">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5635" type="bg_passenger" depart="3381.00">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5636" type="bg_passenger" depart="3381.60">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5637" type="bg_passenger" depart="3382.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5638" type="bg_passenger" depart="3382.80">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5 F5F6"/>
    </vehicle>
    <vehicle id="bg5639" type="bg_passenger" depart="3383.40">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5640" type="bg_passenger" depart="3384.00">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg5641" type="bg_passenger" depart="3384.60">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5642" type="bg_passenger" depart="3385.20">
        <route edges="A5A4 A4B4 B4C4 C4D4 D4E4 E4E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5643" type="bg_passenger" depart="3385.80">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5644" type="bg_passenger" depart="3386.40">
        <route edges="C6C5 C5C4 C4C3 C3D3 D3E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5645" type="bg_passenger" depart="3387.00">
        <route edges="C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg5646" type="bg_passenger" depart="3387.60">
        <route edges="F5F6 F6G6 G6G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5647" type="bg_passenger" depart="3388.20">
        <route edges="F1G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5648" type="bg_passenger" depart="3388.80">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5649" type="bg_passenger" depart="3389.40">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg5650" type="bg_passenger" depart="3390.00">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5651" type="bg_passenger" depart="3390.60">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5652" type="bg_passenger" depart="3391.20">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5653" type="bg_passenger" depart="3391.80">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5654" type="bg_passenger" depart="3392.40">
        <route edges="D6D5 D5D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg5655" type="bg_passenger" depart="3393.00">
        <route edges="B2C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5656" type="bg_passenger" depart="3393.60">
        <route edges="F4F5 F5E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5657" type="bg_passenger" depart="3394.20">
        <route edges="C2D2 D2D3 D3D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5658" type="bg_passenger" depart="3394.80">
        <route edges="G3G4 G4G5 G5F5 F5E5 E5D5 D5D4"/>
    </vehicle>
    <vehicle id="bg5659" type="bg_passenger" depart="3395.40">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5660" type="bg_passenger" depart="3396.00">
        <route edges="E6F6 F6F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5661" type="bg_passenger" depart="3396.60">
        <route edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5662" type="bg_passenger" depart="3397.20">
        <route edges="D6C6 C6B6 B6A6 A6A5 A5A4"/>
    </vehicle>
    <vehicle id="bg5663" type="bg_passenger" depart="3397.80">
        <route edges="B2A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5664" type="bg_passenger" depart="3398.40">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5665" type="bg_passenger" depart="3399.00">
        <route edges="E2F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5666" type="bg_passenger" depart="3399.60">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg5667" type="bg_passenger" depart="3400.20">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5668" type="bg_passenger" depart="3400.80">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5669" type="bg_passenger" depart="3401.40">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5670" type="bg_passenger" depart="3402.00">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg5671" type="bg_passenger" depart="3402.60">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5672" type="bg_passenger" depart="3403.20">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5673" type="bg_passenger" depart="3403.80">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5674" type="bg_passenger" depart="3404.40">
        <route edges="B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5675" type="bg_passenger" depart="3405.00">
        <route edges="C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5676" type="bg_passenger" depart="3405.60">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5677" type="bg_passenger" depart="3406.20">
        <route edges="D2D3 D3D4 D4D5 D5E5 E5F5"/>
    </vehicle>
    <vehicle id="bg5678" type="bg_passenger" depart="3406.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg5679" type="bg_passenger" depart="3407.40">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg5680" type="bg_passenger" depart="3408.00">
        <route edges="E5E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg5681" type="bg_passenger" depart="3408.60">
        <route edges="A5A6 A6B6 B6B5 B5B4 B4B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5682" type="bg_passenger" depart="3409.20">
        <route edges="G5G4 G4G3 G3G2 G2F2 F2E2 E2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg5683" type="bg_passenger" depart="3409.80">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5684" type="bg_passenger" depart="3410.40">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5685" type="bg_passenger" depart="3411.00">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5686" type="bg_passenger" depart="3411.60">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2F1 F1F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5687" type="bg_passenger" depart="3412.20">
        <route edges="D2D3 D3E3 E3F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5688" type="bg_passenger" depart="3412.80">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg5689" type="bg_passenger" depart="3413.40">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5690" type="bg_passenger" depart="3414.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5E5 E5E4"/>
    </vehicle>
    <vehicle id="bg5691" type="bg_passenger" depart="3414.60">
        <route edges="B3C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5692" type="bg_passenger" depart="3415.20">
        <route edges="D3C3 C3B3 B3B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5693" type="bg_passenger" depart="3415.80">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6 C6B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5694" type="bg_passenger" depart="3416.40">
        <route edges="G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5695" type="bg_passenger" depart="3417.00">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5696" type="bg_passenger" depart="3417.60">
        <route edges="D4C4 C4B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5697" type="bg_passenger" depart="3418.20">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg5698" type="bg_passenger" depart="3418.80">
        <route edges="E4E5 E5D5 D5D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5699" type="bg_passenger" depart="3419.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg5700" type="bg_passenger" depart="3420.00">
        <route edges="B5B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5701" type="bg_passenger" depart="3420.60">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5702" type="bg_passenger" depart="3421.20">
        <route edges="E4E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5703" type="bg_passenger" depart="3421.80">
        <route edges="F5G5 G5G4 G4G3 G3G2 G2F2 F2E2 E2E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5704" type="bg_passenger" depart="3422.40">
        <route edges="A2B2 B2B3 B3B4 B4B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5705" type="bg_passenger" depart="3423.00">
        <route edges="F4F3 F3E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg5706" type="bg_passenger" depart="3423.60">
        <route edges="D5D4 D4D3 D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg5707" type="bg_passenger" depart="3424.20">
        <route edges="D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4E4"/>
    </vehicle>
    <vehicle id="bg5708" type="bg_passenger" depart="3424.80">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5709" type="bg_passenger" depart="3425.40">
        <route edges="D2D3 D3D4 D4D5 D5D6 D6E6 E6F6"/>
    </vehicle>
    <vehicle id="bg5710" type="bg_passenger" depart="3426.00">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5E5 E5D5 D5C5 C5B5 B5A5"/>
    </vehicle>
    <vehicle id="bg5711" type="bg_passenger" depart="3426.60">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5712" type="bg_passenger" depart="3427.20">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5713" type="bg_passenger" depart="3427.80">
        <route edges="C4C5 C5B5 B5A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5714" type="bg_passenger" depart="3428.40">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg5715" type="bg_passenger" depart="3429.00">
        <route edges="C5B5 B5B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg5716" type="bg_passenger" depart="3429.60">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5717" type="bg_passenger" depart="3430.20">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5718" type="bg_passenger" depart="3430.80">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg5719" type="bg_passenger" depart="3431.40">
        <route edges="A6A5 A5A4 A4B4 B4C4 C4D4 D4E4 E4F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5720" type="bg_passenger" depart="3432.00">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5721" type="bg_passenger" depart="3432.60">
        <route edges="D5C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5722" type="bg_passenger" depart="3433.20">
        <route edges="F0E0 E0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5723" type="bg_passenger" depart="3433.80">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5724" type="bg_passenger" depart="3434.40">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5725" type="bg_passenger" depart="3435.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5726" type="bg_passenger" depart="3435.60">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6B6 B6B5"/>
    </vehicle>
    <vehicle id="bg5727" type="bg_passenger" depart="3436.20">
        <route edges="E4E5 E5F5 F5G5 G5G4 G4G3 G3G2 G2G1 G1G0 G0F0 F0F1"/>
    </vehicle>
    <vehicle id="bg5728" type="bg_passenger" depart="3436.80">
        <route edges="B4B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5729" type="bg_passenger" depart="3437.40">
        <route edges="F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5730" type="bg_passenger" depart="3438.00">
        <route edges="B3B4 B4B5 B5B6 B6A6"/>
    </vehicle>
    <vehicle id="bg5731" type="bg_passenger" depart="3438.60">
        <route edges="D6C6 C6C5 C5D5 D5E5 E5F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5732" type="bg_passenger" depart="3439.20">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5733" type="bg_passenger" depart="3439.80">
        <route edges="G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5734" type="bg_passenger" depart="3440.40">
        <route edges="D2D3 D3D4 D4D5 D5C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5735" type="bg_passenger" depart="3441.00">
        <route edges="C4C5 C5D5 D5D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5736" type="bg_passenger" depart="3441.60">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5737" type="bg_passenger" depart="3442.20">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5738" type="bg_passenger" depart="3442.80">
        <route edges="C4D4 D4E4 E4F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5739" type="bg_passenger" depart="3443.40">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg5740" type="bg_passenger" depart="3444.00">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5741" type="bg_passenger" depart="3444.60">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5742" type="bg_passenger" depart="3445.20">
        <route edges="G6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg5743" type="bg_passenger" depart="3445.80">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg5744" type="bg_passenger" depart="3446.40">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg5745" type="bg_passenger" depart="3447.00">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg5746" type="bg_passenger" depart="3447.60">
        <route edges="E1E2 E2E3 E3E4 E4E5 E5E6 E6D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5747" type="bg_passenger" depart="3448.20">
        <route edges="F0F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg5748" type="bg_passenger" depart="3448.80">
        <route edges="C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5749" type="bg_passenger" depart="3449.40">
        <route edges="F0F1 F1F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5750" type="bg_passenger" depart="3450.00">
        <route edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg5751" type="bg_passenger" depart="3450.60">
        <route edges="C2B2 B2B3 B3B4 B4B5 B5C5 C5D5 D5E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5752" type="bg_passenger" depart="3451.20">
        <route edges="E0D0 D0D1 D1D2 D2E2 E2F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5753" type="bg_passenger" depart="3451.80">
        <route edges="G4G3 G3F3 F3E3 E3D3 D3C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg5754" type="bg_passenger" depart="3452.40">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg5755" type="bg_passenger" depart="3453.00">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5756" type="bg_passenger" depart="3453.60">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5757" type="bg_passenger" depart="3454.20">
        <route edges="G6F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg5758" type="bg_passenger" depart="3454.80">
        <route edges="G6F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5759" type="bg_passenger" depart="3455.40">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5760" type="bg_passenger" depart="3456.00">
        <route edges="E3F3 F3F2 F2F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5761" type="bg_passenger" depart="3456.60">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg5762" type="bg_passenger" depart="3457.20">
        <route edges="A5B5 B5C5 C5C4 C4C3"/>
    </vehicle>
    <vehicle id="bg5763" type="bg_passenger" depart="3457.80">
        <route edges="D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5764" type="bg_passenger" depart="3458.40">
        <route edges="E6F6 F6G6 G6G5 G5G4 G4G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5765" type="bg_passenger" depart="3459.00">
        <route edges="B3A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6E6"/>
    </vehicle>
    <vehicle id="bg5766" type="bg_passenger" depart="3459.60">
        <route edges="C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg5767" type="bg_passenger" depart="3460.20">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5768" type="bg_passenger" depart="3460.80">
        <route edges="C5C4 C4D4 D4E4 E4F4"/>
    </vehicle>
    <vehicle id="bg5769" type="bg_passenger" depart="3461.40">
        <route edges="D2D3 D3D4 D4D5 D5D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg5770" type="bg_passenger" depart="3462.00">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1G1 G1G0"/>
    </vehicle>
    <vehicle id="bg5771" type="bg_passenger" depart="3462.60">
        <route edges="D1D2 D2E2 E2F2 F2G2 G2G1"/>
    </vehicle>
    <vehicle id="bg5772" type="bg_passenger" depart="3463.20">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5B5"/>
    </vehicle>
    <vehicle id="bg5773" type="bg_passenger" depart="3463.80">
        <route edges="F2G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5774" type="bg_passenger" depart="3464.40">
        <route edges="C6B6 B6B5 B5C5 C5D5 D5E5 E5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5775" type="bg_passenger" depart="3465.00">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4E3 E3F3 F3F4"/>
    </vehicle>
    <vehicle id="bg5776" type="bg_passenger" depart="3465.60">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5777" type="bg_passenger" depart="3466.20">
        <route edges="E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5778" type="bg_passenger" depart="3466.80">
        <route edges="E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5779" type="bg_passenger" depart="3467.40">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4E5 E5E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5780" type="bg_passenger" depart="3468.00">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5781" type="bg_passenger" depart="3468.60">
        <route edges="C1C2 C2D2 D2E2 E2F2 F2F3"/>
    </vehicle>
    <vehicle id="bg5782" type="bg_passenger" depart="3469.20">
        <route edges="E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5783" type="bg_passenger" depart="3469.80">
        <route edges="E3E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5784" type="bg_passenger" depart="3470.40">
        <route edges="B4C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5785" type="bg_passenger" depart="3471.00">
        <route edges="G1G2 G2G3 G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5786" type="bg_passenger" depart="3471.60">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5787" type="bg_passenger" depart="3472.20">
        <route edges="E0E1 E1E2 E2E3 E3F3"/>
    </vehicle>
    <vehicle id="bg5788" type="bg_passenger" depart="3472.80">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg5789" type="bg_passenger" depart="3473.40">
        <route edges="F1F2 F2F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5790" type="bg_passenger" depart="3474.00">
        <route edges="E4D4 D4C4 C4B4 B4B5 B5B6"/>
    </vehicle>
    <vehicle id="bg5791" type="bg_passenger" depart="3474.60">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg5792" type="bg_passenger" depart="3475.20">
        <route edges="G2G3 G3G4 G4G5 G5F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg5793" type="bg_passenger" depart="3475.80">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg5794" type="bg_passenger" depart="3476.40">
        <route edges="A5A6 A6B6 B6C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5795" type="bg_passenger" depart="3477.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5796" type="bg_passenger" depart="3477.60">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5797" type="bg_passenger" depart="3478.20">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg5798" type="bg_passenger" depart="3478.80">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5799" type="bg_passenger" depart="3479.40">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg5800" type="bg_passenger" depart="3480.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg5801" type="bg_passenger" depart="3480.60">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5802" type="bg_passenger" depart="3481.20">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5803" type="bg_passenger" depart="3481.80">
        <route edges="C5B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5804" type="bg_passenger" depart="3482.40">
        <route edges="F4G4 G4G3 G3G2 G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5805" type="bg_passenger" depart="3483.00">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5806" type="bg_passenger" depart="3483.60">
        <route edges="G0F0 F0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5807" type="bg_passenger" depart="3484.20">
        <route edges="E1F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5808" type="bg_passenger" depart="3484.80">
        <route edges="D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5809" type="bg_passenger" depart="3485.40">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg5810" type="bg_passenger" depart="3486.00">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5811" type="bg_passenger" depart="3486.60">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5812" type="bg_passenger" depart="3487.20">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2G2"/>
    </vehicle>
    <vehicle id="bg5813" type="bg_passenger" depart="3487.80">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5814" type="bg_passenger" depart="3488.40">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4A5 A5B5 B5C5"/>
    </vehicle>
    <vehicle id="bg5815" type="bg_passenger" depart="3489.00">
        <route edges="F4G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5816" type="bg_passenger" depart="3489.60">
        <route edges="E3F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5817" type="bg_passenger" depart="3490.20">
        <route edges="D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5818" type="bg_passenger" depart="3490.80">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1F1 F1G1 G1G2 G2G3 G3G4 G4G5 G5G6"/>
    </vehicle>
    <vehicle id="bg5819" type="bg_passenger" depart="3491.40">
        <route edges="E2D2 D2C2 C2C3 C3C4 C4C5 C5C6"/>
    </vehicle>
    <vehicle id="bg5820" type="bg_passenger" depart="3492.00">
        <route edges="A1A2 A2A3 A3A4 A4A5 A5A6 A6B6 B6C6 C6D6 D6D5"/>
    </vehicle>
    <vehicle id="bg5821" type="bg_passenger" depart="3492.60">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5822" type="bg_passenger" depart="3493.20">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg5823" type="bg_passenger" depart="3493.80">
        <route edges="E2F2 F2F3 F3F4 F4F5 F5F6 F6E6 E6D6"/>
    </vehicle>
    <vehicle id="bg5824" type="bg_passenger" depart="3494.40">
        <route edges="D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg5825" type="bg_passenger" depart="3495.00">
        <route edges="G3G4 G4F4 F4E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg5826" type="bg_passenger" depart="3495.60">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5827" type="bg_passenger" depart="3496.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5828" type="bg_passenger" depart="3496.80">
        <route edges="B3C3 C3D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5829" type="bg_passenger" depart="3497.40">
        <route edges="F4G4 G4G5 G5F5 F5E5 E5D5 D5C5 C5B5 B5A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5830" type="bg_passenger" depart="3498.00">
        <route edges="G3G4 G4G5 G5G6 G6F6 F6E6 E6D6 D6C6 C6B6"/>
    </vehicle>
    <vehicle id="bg5831" type="bg_passenger" depart="3498.60">
        <route edges="B3A3 A3A4 A4A5 A5B5 B5C5 C5D5 D5D6 D6C6"/>
    </vehicle>
    <vehicle id="bg5832" type="bg_passenger" depart="3499.20">
        <route edges="E5E4 E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5833" type="bg_passenger" depart="3499.80">
        <route edges="B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5834" type="bg_passenger" depart="3500.40">
        <route edges="F3E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5835" type="bg_passenger" depart="3501.00">
        <route edges="F3F4 F4F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5836" type="bg_passenger" depart="3501.60">
        <route edges="B5B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5837" type="bg_passenger" depart="3502.20">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4D5 D5E5"/>
    </vehicle>
    <vehicle id="bg5838" type="bg_passenger" depart="3502.80">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5839" type="bg_passenger" depart="3503.40">
        <route edges="F3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5840" type="bg_passenger" depart="3504.00">
        <route edges="G0G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5841" type="bg_passenger" depart="3504.60">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5842" type="bg_passenger" depart="3505.20">
        <route edges="F3F4 F4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5843" type="bg_passenger" depart="3505.80">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5844" type="bg_passenger" depart="3506.40">
        <route edges="B4B5 B5C5 C5D5 D5D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg5845" type="bg_passenger" depart="3507.00">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg5846" type="bg_passenger" depart="3507.60">
        <route edges="G5G6 G6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1E1"/>
    </vehicle>
    <vehicle id="bg5847" type="bg_passenger" depart="3508.20">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5848" type="bg_passenger" depart="3508.80">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5D5 D5D6"/>
    </vehicle>
    <vehicle id="bg5849" type="bg_passenger" depart="3509.40">
        <route edges="C6B6 B6B5 B5B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5850" type="bg_passenger" depart="3510.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5851" type="bg_passenger" depart="3510.60">
        <route edges="D1D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5852" type="bg_passenger" depart="3511.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2D3 D3D4 D4D5 D5C5"/>
    </vehicle>
    <vehicle id="bg5853" type="bg_passenger" depart="3511.80">
        <route edges="A3A4 A4B4 B4C4 C4C5"/>
    </vehicle>
    <vehicle id="bg5854" type="bg_passenger" depart="3512.40">
        <route edges="D3C3 C3C4 C4C5 C5D5 D5E5 E5F5 F5G5"/>
    </vehicle>
    <vehicle id="bg5855" type="bg_passenger" depart="3513.00">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5856" type="bg_passenger" depart="3513.60">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5857" type="bg_passenger" depart="3514.20">
        <route edges="D5D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5858" type="bg_passenger" depart="3514.80">
        <route edges="E5F5 F5F4 F4F3 F3F2 F2F1 F1F0"/>
    </vehicle>
    <vehicle id="bg5859" type="bg_passenger" depart="3515.40">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5860" type="bg_passenger" depart="3516.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5861" type="bg_passenger" depart="3516.60">
        <route edges="G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5862" type="bg_passenger" depart="3517.20">
        <route edges="E0F0 F0F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5863" type="bg_passenger" depart="3517.80">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg5864" type="bg_passenger" depart="3518.40">
        <route edges="G5G6 G6F6 F6E6 E6D6 D6C6 C6B6 B6B5 B5A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5865" type="bg_passenger" depart="3519.00">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4F4 F4F3 F3F2 F2E2"/>
    </vehicle>
    <vehicle id="bg5866" type="bg_passenger" depart="3519.60">
        <route edges="B4C4 C4D4 D4E4 E4F4 F4G4 G4G3 G3G2 G2G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5867" type="bg_passenger" depart="3520.20">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D5"/>
    </vehicle>
    <vehicle id="bg5868" type="bg_passenger" depart="3520.80">
        <route edges="F4F5 F5E5 E5E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg5869" type="bg_passenger" depart="3521.40">
        <route edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg5870" type="bg_passenger" depart="3522.00">
        <route edges="C6B6 B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg5871" type="bg_passenger" depart="3522.60">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg5872" type="bg_passenger" depart="3523.20">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4B5"/>
    </vehicle>
    <vehicle id="bg5873" type="bg_passenger" depart="3523.80">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg5874" type="bg_passenger" depart="3524.40">
        <route edges="F2G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5875" type="bg_passenger" depart="3525.00">
        <route edges="F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5876" type="bg_passenger" depart="3525.60">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3F3 F3F2"/>
    </vehicle>
    <vehicle id="bg5877" type="bg_passenger" depart="3526.20">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5C5 C5B5"/>
    </vehicle>
    <vehicle id="bg5878" type="bg_passenger" depart="3526.80">
        <route edges="B6A6 A6A5 A5A4 A4A3 A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg5879" type="bg_passenger" depart="3527.40">
        <route edges="B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg5880" type="bg_passenger" depart="3528.00">
        <route edges="A6B6 B6C6 C6D6 D6E6 E6E5 E5E4 E4E3"/>
    </vehicle>
    <vehicle id="bg5881" type="bg_passenger" depart="3528.60">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5882" type="bg_passenger" depart="3529.20">
        <route edges="E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5883" type="bg_passenger" depart="3529.80">
        <route edges="C4B4 B4B5 B5C5 C5D5 D5E5 E5F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5884" type="bg_passenger" depart="3530.40">
        <route edges="F3F2 F2F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5885" type="bg_passenger" depart="3531.00">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5886" type="bg_passenger" depart="3531.60">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5887" type="bg_passenger" depart="3532.20">
        <route edges="G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5888" type="bg_passenger" depart="3532.80">
        <route edges="C4C5 C5D5 D5E5 E5E4 E4F4"/>
    </vehicle>
    <vehicle id="bg5889" type="bg_passenger" depart="3533.40">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5890" type="bg_passenger" depart="3534.00">
        <route edges="G5G4 G4F4 F4E4 E4D4 D4C4 C4B4 B4A4 A4A5 A5A6"/>
    </vehicle>
    <vehicle id="bg5891" type="bg_passenger" depart="3534.60">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6G6 G6G5 G5F5"/>
    </vehicle>
    <vehicle id="bg5892" type="bg_passenger" depart="3535.20">
        <route edges="F3G3 G3G2 G2G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg5893" type="bg_passenger" depart="3535.80">
        <route edges="D1D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3F3"/>
    </vehicle>
    <vehicle id="bg5894" type="bg_passenger" depart="3536.40">
        <route edges="G4G3 G3G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5895" type="bg_passenger" depart="3537.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg5896" type="bg_passenger" depart="3537.60">
        <route edges="F6E6 E6D6 D6C6 C6C5"/>
    </vehicle>
    <vehicle id="bg5897" type="bg_passenger" depart="3538.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4G4 G4G5"/>
    </vehicle>
    <vehicle id="bg5898" type="bg_passenger" depart="3538.80">
        <route edges="F4F5 F5E5 E5D5 D5C5 C5C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5899" type="bg_passenger" depart="3539.40">
        <route edges="D2E2 E2F2 F2F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5900" type="bg_passenger" depart="3540.00">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg5901" type="bg_passenger" depart="3540.60">
        <route edges="F1F2 F2F3 F3F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5902" type="bg_passenger" depart="3541.20">
        <route edges="G4G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg5903" type="bg_passenger" depart="3541.80">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg5904" type="bg_passenger" depart="3542.40">
        <route edges="E1F1 F1F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5905" type="bg_passenger" depart="3543.00">
        <route edges="C0D0 D0E0 E0F0 F0F1 F1F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5906" type="bg_passenger" depart="3543.60">
        <route edges="F1G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg5907" type="bg_passenger" depart="3544.20">
        <route edges="D6D5 D5D4 D4D3 D3D2 D2E2 E2F2 F2F1"/>
    </vehicle>
    <vehicle id="bg5908" type="bg_passenger" depart="3544.80">
        <route edges="G6G5 G5G4 G4G3 G3G2 G2G1 G1F1 F1E1"/>
    </vehicle>
    <vehicle id="bg5909" type="bg_passenger" depart="3545.40">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4A5 A5A6 A6B6"/>
    </vehicle>
    <vehicle id="bg5910" type="bg_passenger" depart="3546.00">
        <route edges="D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg5911" type="bg_passenger" depart="3546.60">
        <route edges="B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg5912" type="bg_passenger" depart="3547.20">
        <route edges="C5C6 C6D6 D6E6 E6E5 E5E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg5913" type="bg_passenger" depart="3547.80">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5914" type="bg_passenger" depart="3548.40">
        <route edges="A5B5 B5B4 B4B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5915" type="bg_passenger" depart="3549.00">
        <route edges="A6B6 B6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5916" type="bg_passenger" depart="3549.60">
        <route edges="G5G4 G4G3 G3F3 F3E3 E3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg5917" type="bg_passenger" depart="3550.20">
        <route edges="F2G2 G2G1 G1G0 G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5918" type="bg_passenger" depart="3550.80">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5919" type="bg_passenger" depart="3551.40">
        <route edges="D2E2 E2F2 F2F3 F3F4 F4F5 F5E5"/>
    </vehicle>
    <vehicle id="bg5920" type="bg_passenger" depart="3552.00">
        <route edges="D0D1 D1D2 D2D3 D3E3 E3F3 F3G3 G3G2"/>
    </vehicle>
    <vehicle id="bg5921" type="bg_passenger" depart="3552.60">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4E5"/>
    </vehicle>
    <vehicle id="bg5922" type="bg_passenger" depart="3553.20">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2G2 G2G3"/>
    </vehicle>
    <vehicle id="bg5923" type="bg_passenger" depart="3553.80">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg5924" type="bg_passenger" depart="3554.40">
        <route edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4E5 E5F5"/>
    </vehicle>
    <vehicle id="bg5925" type="bg_passenger" depart="3555.00">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg5926" type="bg_passenger" depart="3555.60">
        <route edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg5927" type="bg_passenger" depart="3556.20">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg5928" type="bg_passenger" depart="3556.80">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5929" type="bg_passenger" depart="3557.40">
        <route edges="G1G2 G2F2 F2E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5930" type="bg_passenger" depart="3558.00">
        <route edges="C4C3 C3D3 D3E3 E3F3 F3F4 F4G4"/>
    </vehicle>
    <vehicle id="bg5931" type="bg_passenger" depart="3558.60">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg5932" type="bg_passenger" depart="3559.20">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg5933" type="bg_passenger" depart="3559.80">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg5934" type="bg_passenger" depart="3560.40">
        <route edges="D4E4 E4F4 F4F5 F5G5 G5G4"/>
    </vehicle>
    <vehicle id="bg5935" type="bg_passenger" depart="3561.00">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg5936" type="bg_passenger" depart="3561.60">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg5937" type="bg_passenger" depart="3562.20">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg5938" type="bg_passenger" depart="3562.80">
        <route edges="E5E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg5939" type="bg_passenger" depart="3563.40">
        <route edges="C2D2 D2E2 E2F2 F2F1 F1G1 G1G2"/>
    </vehicle>
    <vehicle id="bg5940" type="bg_passenger" depart="3564.00">
        <route edges="G6F6 F6E6 E6D6 D6C6 C6C5 C5C4 C4B4 B4B5"/>
    </vehicle>
    <vehicle id="bg5941" type="bg_passenger" depart="3564.60">
        <route edges="F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5942" type="bg_passenger" depart="3565.20">
        <route edges="C5C6 C6D6 D6E6 E6F6 F6F5 F5F4 F4F3 F3G3 G3G4"/>
    </vehicle>
    <vehicle id="bg5943" type="bg_passenger" depart="3565.80">
        <route edges="G2G1 G1F1 F1E1 E1D1"/>
    </vehicle>
    <vehicle id="bg5944" type="bg_passenger" depart="3566.40">
        <route edges="D5E5 E5E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg5945" type="bg_passenger" depart="3567.00">
        <route edges="E2E1 E1F1 F1F2 F2F3 F3F4 F4F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5946" type="bg_passenger" depart="3567.60">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg5947" type="bg_passenger" depart="3568.20">
        <route edges="E3F3 F3F4 F4F5 F5F6 F6E6 E6D6 D6C6 C6B6 B6A6 A6A5"/>
    </vehicle>
    <vehicle id="bg5948" type="bg_passenger" depart="3568.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg5949" type="bg_passenger" depart="3569.40">
        <route edges="C3C4 C4C5 C5D5 D5E5 E5F5 F5G5 G5G4 G4F4"/>
    </vehicle>
    <vehicle id="bg5950" type="bg_passenger" depart="3570.00">
        <route edges="D2E2 E2E3 E3E4 E4F4"/>
    </vehicle>
    <vehicle id="bg5951" type="bg_passenger" depart="3570.60">
        <route edges="F3G3 G3G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5952" type="bg_passenger" depart="3571.20">
        <route edges="F1G1 G1G2 G2F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg5953" type="bg_passenger" depart="3571.80">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5954" type="bg_passenger" depart="3572.40">
        <route edges="A6B6 B6C6 C6D6 D6D5 D5D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5955" type="bg_passenger" depart="3573.00">
        <route edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5956" type="bg_passenger" depart="3573.60">
        <route edges="B6C6 C6D6 D6E6 E6F6 F6F5 F5F4"/>
    </vehicle>
    <vehicle id="bg5957" type="bg_passenger" depart="3574.20">
        <route edges="D6E6 E6E5 E5E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg5958" type="bg_passenger" depart="3574.80">
        <route edges="G3F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg5959" type="bg_passenger" depart="3575.40">
        <route edges="F4E4 E4D4 D4C4 C4B4 B4B5 B5B6 B6C6"/>
    </vehicle>
    <vehicle id="bg5960" type="bg_passenger" depart="3576.00">
        <route edges="G0F0 F0E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg5961" type="bg_passenger" depart="3576.60">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4D5 D5D6 D6E6 E6E5"/>
    </vehicle>
    <vehicle id="bg5962" type="bg_passenger" depart="3577.20">
        <route edges="B4B5 B5C5 C5D5 D5E5 E5E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg5963" type="bg_passenger" depart="3577.80">
        <route edges="E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg5964" type="bg_passenger" depart="3578.40">
        <route edges="F2F1 F1E1 E1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg5965" type="bg_passenger" depart="3579.00">
        <route edges="D0D1 D1D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg5966" type="bg_passenger" depart="3579.60">
        <route edges="F2F3 F3F4 F4F5 F5E5 E5D5"/>
    </vehicle>
    <vehicle id="bg5967" type="bg_passenger" depart="3580.20">
        <route edges="E4E5 E5D5 D5D4 D4D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg5968" type="bg_passenger" depart="3580.80">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1F1"/>
    </vehicle>
    <vehicle id="bg5969" type="bg_passenger" depart="3581.40">
        <route edges="F5F6 F6E6 E6D6 D6D5 D5D4 D4D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg5970" type="bg_passenger" depart="3582.00">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg5971" type="bg_passenger" depart="3582.60">
        <route edges="D6C6 C6C5 C5C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1"/>
    </vehicle>
    <vehicle id="bg5972" type="bg_passenger" depart="3583.20">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4 F4G4 G4G3"/>
    </vehicle>
    <vehicle id="bg5973" type="bg_passenger" depart="3583.80">
        <route edges="A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1"/>
    </vehicle>
    <vehicle id="bg5974" type="bg_passenger" depart="3584.40">
        <route edges="F6E6 E6D6 D6D5 D5D4 D4D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg5975" type="bg_passenger" depart="3585.00">
        <route edges="G2G3 G3F3 F3E3 E3D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5976" type="bg_passenger" depart="3585.60">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg5977" type="bg_passenger" depart="3586.20">
        <route edges="G3G2 G2F2 F2E2 E2D2 D2C2 C2C3 C3C4 C4C5 C5C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5978" type="bg_passenger" depart="3586.80">
        <route edges="B5A5 A5A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg5979" type="bg_passenger" depart="3587.40">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4B5 B5B6 B6C6 C6D6"/>
    </vehicle>
    <vehicle id="bg5980" type="bg_passenger" depart="3588.00">
        <route edges="G0G1 G1G2 G2G3 G3G4 G4G5 G5F5 F5F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5981" type="bg_passenger" depart="3588.60">
        <route edges="E5E6 E6D6 D6C6 C6B6 B6A6 A6A5 A5A4 A4A3"/>
    </vehicle>
    <vehicle id="bg5982" type="bg_passenger" depart="3589.20">
        <route edges="F5F4 F4F3 F3F2 F2E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg5983" type="bg_passenger" depart="3589.80">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1G1"/>
    </vehicle>
    <vehicle id="bg5984" type="bg_passenger" depart="3590.40">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg5985" type="bg_passenger" depart="3591.00">
        <route edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6F6 F6G6"/>
    </vehicle>
    <vehicle id="bg5986" type="bg_passenger" depart="3591.60">
        <route edges="D5D6 D6C6 C6B6 B6B5 B5B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg5987" type="bg_passenger" depart="3592.20">
        <route edges="F0G0 G0G1 G1F1 F1E1 E1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg5988" type="bg_passenger" depart="3592.80">
        <route edges="C1C2 C2C3 C3C4 C4C5 C5C6 C6D6 D6E6 E6F6 F6G6 G6G5"/>
    </vehicle>
    <vehicle id="bg5989" type="bg_passenger" depart="3593.40">
        <route edges="F3G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5990" type="bg_passenger" depart="3594.00">
        <route edges="G4G5 G5F5 F5F4 F4F3 F3F2 F2F1 F1G1 G1G0 G0F0"/>
    </vehicle>
    <vehicle id="bg5991" type="bg_passenger" depart="3594.60">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4E5 E5E6 E6F6 F6F5"/>
    </vehicle>
    <vehicle id="bg5992" type="bg_passenger" depart="3595.20">
        <route edges="D6E6 E6F6 F6F5 F5F4 F4F3 F3F2 F2F1 F1F0 F0G0"/>
    </vehicle>
    <vehicle id="bg5993" type="bg_passenger" depart="3595.80">
        <route edges="F3G3 G3G4 G4G5 G5G6 G6F6"/>
    </vehicle>
    <vehicle id="bg5994" type="bg_passenger" depart="3596.40">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    </vehicle>
    <vehicle id="bg5995" type="bg_passenger" depart="3597.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg5996" type="bg_passenger" depart="3597.60">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2F1 F1F0 F0E0"/>
    </vehicle>
    <vehicle id="bg5997" type="bg_passenger" depart="3598.20">
        <route edges="F2G2 G2G3 G3G4 G4F4 F4E4 E4D4 D4C4 C4C5 C5D5"/>
    </vehicle>
    <vehicle id="bg5998" type="bg_passenger" depart="3598.80">
        <route edges="B5C5 C5C4 C4C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg5999" type="bg_passenger" depart="3599.40">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0F0 F0G0 G0G1 G1G2 G2G3 G3G4"/>
    </vehicle>
    <vehicle id="bg6000" type="bg_passenger" depart="3600.00">
        <route edges="C6D6 D6E6 E6F6 F6G6 G6G5 G5G4 G4F4"/>
    </vehicle>
</routes>
